# Unit tests of the io layer: units, config validation, YAML paths, HDF5, CSV, atomic files.
# The discovered test names carry no "io", so io_all runs the whole binary for `ctest -R io`
# (or `ctest -L io`).
demcal_add_test(NAME test_io
  SOURCES
    test_atomic_file.cpp
    test_config_node.cpp
    test_csv.cpp
    test_hdf5_file.cpp
    test_provenance.cpp
    test_units.cpp
    test_yaml_path.cpp
  LIBS demcal_io
)
add_test(NAME io_all COMMAND test_io)
set_tests_properties(io_all PROPERTIES LABELS "io" TIMEOUT 10)
