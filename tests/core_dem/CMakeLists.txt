# tests for core_dem
