# The OpenGL 1.x / GLU / OSMesa front end (libsoftlight-gl).
