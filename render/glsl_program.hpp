#pragma once
// A GLSL 1.20 program (the OSMesa context is GL 2.1) compiled and linked in the
// current context. GL stays out of the header: callers that use it include GL too.
// The program belongs to the context that was current when it was built; the context
// frees it when destroyed.

#include <string>

namespace aquapool::render {

// Compiles and links; throws RenderError with the driver's log, prefixed with `name`.
unsigned build_glsl_program(const std::string& name, const char* vertex_source, const char* fragment_source);

}  // namespace aquapool::render
