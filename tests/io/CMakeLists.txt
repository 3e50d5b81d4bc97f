# Unit tests of the io layer: units, config validation, YAML paths, HDF5, CSV, atomic files.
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
