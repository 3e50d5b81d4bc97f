# tests for experiments
