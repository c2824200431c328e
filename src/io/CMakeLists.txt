target_sources(softlight PRIVATE png.cpp)
# mesh import (mesh_import.cpp and friends) and the scene file parser (scene_file.cpp)
# add their sources below.
