# The command's helpers: contact sheets and their bitmap font.
softlight_test(sheet_test unit sheet_test.cpp)
