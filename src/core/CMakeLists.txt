target_sources(softlight PRIVATE error.cpp image.cpp math.cpp thread_pool.cpp cpu.cpp)
target_sources(softlight PRIVATE text.cpp sheet.cpp)
