# tests for src/io
