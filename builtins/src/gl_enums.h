// GL enum names for builtins/ sources. <GL/gl.h> gives the GL 1.1 names; the
// rest come from <GL/glext.h>, which needs the prototypes switched off.
#pragma once

#define GL_GLEXT_PROTOTYPES 0
#include <GL/gl.h>
#include <GL/glext.h>
