// tinyobjloader's implementation, compiled into the fuzz targets with the same instrumentation
// as the kit's code (the main build links the system's libtinyobjloader_double instead).
#define TINYOBJLOADER_IMPLEMENTATION
#include <tiny_obj_loader.h>
