# Each folder is a layer (see DESIGN.md) and adds its sources to the softlight library.
add_subdirectory(core)
add_subdirectory(lighting)
add_subdirectory(geometry)
add_subdirectory(raster)
add_subdirectory(scene)
add_subdirectory(io)
add_subdirectory(gl)
add_subdirectory(effects)
