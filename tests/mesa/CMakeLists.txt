# Mesa comparison tests
