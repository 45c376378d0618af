// OpenGL through GLEW (3.3 core), included in one place.
#pragma once

#include <GL/glew.h>
