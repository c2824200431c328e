# tests for src/geometry
