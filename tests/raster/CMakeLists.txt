# tests for src/raster
