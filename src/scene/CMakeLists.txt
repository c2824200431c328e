# Scene, Camera, the Renderer and render(); shadow maps and global illumination.
softlight_layer(scene camera.cpp render.cpp global_illumination.cpp shadow_maps.cpp)
