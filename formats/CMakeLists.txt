# Binary layouts shared by an importer and an exporter of the same format.
add_subdirectory(mdl)
