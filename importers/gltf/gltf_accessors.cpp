// Accessor reading with every offset, stride and count checked against the buffers
// (tinygltf leaves most of that to us), integer normalisation, and sparse substitution
// (tinygltf parses sparse accessors but does not apply them).
#include "importers/gltf/gltf_internal.h"

#include <algorithm>
#include <cstring>

namespace gb::gltf_in {
namespace {

struct Layout {
  const uint8_t* base = nullptr; // first element
  size_t stride = 0;
  int component_size = 0;
};

std::string accessor_name(int accessor, const std::string& what) {
  return "accessor " + std::to_string(accessor) + " (" + what + ")";
}

int component_size(const Context& ctx, int type, const std::string& name) {
  const int size = tinygltf::GetComponentSizeInBytes(uint32_t(type));
  if (size <= 0) ctx.fail(name + ": unknown componentType " + std::to_string(type));
  return size;
}

// The bytes [offset, offset + length) of buffer view `view`, checked.
const uint8_t* view_bytes(const Context& ctx, int view, size_t offset, size_t length,
                          const std::string& name) {
  const auto& views = ctx.model.bufferViews;
  if (view < 0 || size_t(view) >= views.size())
    ctx.fail(name + ": buffer view " + std::to_string(view) + " does not exist (" +
             std::to_string(views.size()) + " buffer views)");
  const tinygltf::BufferView& v = views[size_t(view)];
  if (v.buffer < 0 || size_t(v.buffer) >= ctx.model.buffers.size())
    ctx.fail(name + ": buffer view " + std::to_string(view) + " names missing buffer " +
             std::to_string(v.buffer));
  const auto& data = ctx.model.buffers[size_t(v.buffer)].data;
  const std::string buffer = "buffer " + std::to_string(v.buffer);
  if (v.byteOffset > data.size() || v.byteLength > data.size() - v.byteOffset)
    ctx.fail(name + ": buffer view " + std::to_string(view) + " ends " +
             std::to_string(v.byteOffset + v.byteLength - data.size()) + " bytes past the end of " +
             buffer + " (" + std::to_string(data.size()) + " bytes)");
  if (offset > v.byteLength || length > v.byteLength - offset)
    ctx.fail(name + ": " + std::to_string(offset + length - v.byteLength) +
             " bytes past the end of buffer view " + std::to_string(view) + " (in " + buffer + ")");
  return data.data() + v.byteOffset + offset;
}

Layout layout_of(const Context& ctx, const tinygltf::Accessor& a, const std::string& name) {
  Layout layout;
  layout.component_size = component_size(ctx, a.componentType, name);
  const int components = tinygltf::GetNumComponentsInType(uint32_t(a.type));
  const size_t element = size_t(layout.component_size) * size_t(components);
  const tinygltf::BufferView& view = ctx.model.bufferViews.at(size_t(a.bufferView));
  layout.stride = view.byteStride ? view.byteStride : element;
  if (view.byteStride && (view.byteStride < element || view.byteStride > 252 ||
                          view.byteStride % size_t(layout.component_size) != 0))
    ctx.fail(name + ": byteStride " + std::to_string(view.byteStride) + " of buffer view " +
             std::to_string(a.bufferView) + " does not fit " + std::to_string(element) +
             "-byte elements (must be >= element size, <= 252, a multiple of the component size)");
  const size_t span = a.count ? layout.stride * (a.count - 1) + element : 0;
  layout.base = view_bytes(ctx, a.bufferView, a.byteOffset, span, name);
  return layout;
}

double component(const uint8_t* p, int type, bool normalized) {
  switch (type) {
  case TINYGLTF_COMPONENT_TYPE_BYTE: {
    const double v = double(int8_t(*p));
    return normalized ? std::max(v / 127.0, -1.0) : v;
  }
  case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
    return normalized ? *p / 255.0 : double(*p);
  case TINYGLTF_COMPONENT_TYPE_SHORT: {
    int16_t v;
    std::memcpy(&v, p, 2);
    return normalized ? std::max(v / 32767.0, -1.0) : double(v);
  }
  case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
    uint16_t v;
    std::memcpy(&v, p, 2);
    return normalized ? v / 65535.0 : double(v);
  }
  case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
    uint32_t v;
    std::memcpy(&v, p, 4);
    return normalized ? v / 4294967295.0 : double(v);
  }
  case TINYGLTF_COMPONENT_TYPE_FLOAT: {
    float v;
    std::memcpy(&v, p, 4);
    return double(v);
  }
  default: { // DOUBLE (5130): not glTF 2.0 but tinygltf knows it
    double v;
    std::memcpy(&v, p, 8);
    return v;
  }
  }
}

void read_elements(const Layout& layout, size_t count, int components, int type, bool normalized,
                   double* out) {
  for (size_t i = 0; i < count; ++i)
    for (int c = 0; c < components; ++c)
      out[i * size_t(components) + size_t(c)] = component(
          layout.base + i * layout.stride + size_t(c * layout.component_size), type, normalized);
}

void apply_sparse(const Context& ctx, const tinygltf::Accessor& a, const std::string& name,
                  AccessorData& data) {
  const auto& sparse = a.sparse;
  if (sparse.count < 0 || size_t(sparse.count) > a.count)
    ctx.fail(name + ": sparse count " + std::to_string(sparse.count) + " exceeds count " +
             std::to_string(a.count));
  const size_t n = size_t(sparse.count);
  const std::string sparse_name = name + " sparse";
  const int index_type = sparse.indices.componentType;
  const int index_size = component_size(ctx, index_type, sparse_name + " indices");
  Layout indices{view_bytes(ctx, sparse.indices.bufferView,
                            size_t(std::max(0, sparse.indices.byteOffset)), n * size_t(index_size),
                            sparse_name + " indices"),
                 size_t(index_size), index_size};
  const int value_size = component_size(ctx, a.componentType, sparse_name + " values");
  const size_t element = size_t(value_size) * size_t(data.components);
  Layout values{view_bytes(ctx, sparse.values.bufferView,
                           size_t(std::max(0, sparse.values.byteOffset)), n * element,
                           sparse_name + " values"),
                element, value_size};
  std::vector<double> index(n);
  read_elements(indices, n, 1, index_type, false, index.data());
  for (size_t i = 0; i < n; ++i) {
    if (index[i] < 0 || index[i] >= double(a.count))
      ctx.fail(sparse_name + ": index " + std::to_string(size_t(index[i])) +
               " out of range (count " + std::to_string(a.count) + ")");
    read_elements(Layout{values.base + i * element, element, value_size}, 1, data.components,
                  a.componentType, a.normalized,
                  data.values.data() + size_t(index[i]) * size_t(data.components));
  }
}

} // namespace

AccessorData read_accessor(const Context& ctx, int index, const std::string& what) {
  const std::string name = accessor_name(index, what);
  if (index < 0 || size_t(index) >= ctx.model.accessors.size())
    ctx.fail(name + ": no such accessor (" + std::to_string(ctx.model.accessors.size()) +
             " accessors)");
  const tinygltf::Accessor& a = ctx.model.accessors[size_t(index)];
  AccessorData data;
  data.components = tinygltf::GetNumComponentsInType(uint32_t(a.type));
  if (data.components <= 0) ctx.fail(name + ": unknown type " + std::to_string(a.type));
  component_size(ctx, a.componentType, name);
  // 2^24 values without data behind them (zeros plus sparse values) is far beyond any model
  // and keeps a hostile count from exhausting memory; with a buffer view, the buffer bounds
  // the count before anything is allocated.
  if (a.count > (size_t(1) << 28) ||
      (a.bufferView < 0 && a.count * size_t(data.components) > (size_t(1) << 24)))
    ctx.fail(name + ": count " + std::to_string(a.count) + " too large");
  data.count = a.count;
  if (a.bufferView >= 0) {
    if (size_t(a.bufferView) >= ctx.model.bufferViews.size())
      view_bytes(ctx, a.bufferView, 0, 0, name); // fails with the message
    const Layout layout = layout_of(ctx, a, name);
    data.values.assign(a.count * size_t(data.components), 0.0);
    read_elements(layout, a.count, data.components, a.componentType, a.normalized,
                  data.values.data());
  } else {
    data.values.assign(a.count * size_t(data.components), 0.0);
  }
  if (a.sparse.isSparse) apply_sparse(ctx, a, name, data);
  return data;
}

} // namespace gb::gltf_in
