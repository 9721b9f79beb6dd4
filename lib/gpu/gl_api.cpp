#include "gpu/gl_api.h"

namespace pv {

const char* load_gl_api(GlApi& api, GlProcLoader loader) {
#define PV_GL_LOAD(type, name)                                        \
  api.name = reinterpret_cast<PFNGL##type##PROC>(loader("gl" #name)); \
  if (api.name == nullptr) return "gl" #name;
  PV_GL_FUNCTIONS(PV_GL_LOAD)
#undef PV_GL_LOAD
  return nullptr;
}

}  // namespace pv
