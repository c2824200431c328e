# tests for src/golden
