# Vectors, matrices, colour, images, the thread pool, errors, the memory check, the
# instruction set the kernels run with.
softlight_layer(core cpu.cpp error.cpp image.cpp math.cpp memory.cpp thread_pool.cpp)
target_link_libraries(softlight_layer_core PUBLIC Threads::Threads)
