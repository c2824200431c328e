# tests for src/lighting
