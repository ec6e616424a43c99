// tsep_context: create and destroy.
#include <new>

#include "capi_internal.hpp"

extern "C" {

int32_t tsep_context_create(tsep_context** out) {
  return tsep::capi::guard([&] {
    tsep::capi::require(out != nullptr, "tsep_context_create", "out is NULL");
    *out = nullptr;
    *out = new tsep_context();
    return TSEP_OK;
  });
}

void tsep_context_destroy(tsep_context* context) { delete context; }

}  // extern "C"
