// Versions, status strings, the thread-local last error and the exception guard of the C ABI.
#include <new>
#include <stdexcept>
#include <string>

#include "capi_internal.hpp"
#include "tsep/error.hpp"
#include "tsep/version.hpp"

// tsep.h spells the version out for C compilers; it must agree with the project's version.
static_assert(TSEP_VERSION_MAJOR == tsep::kVersionMajor &&
                  TSEP_VERSION_MINOR == tsep::kVersionMinor &&
                  TSEP_VERSION_PATCH == tsep::kVersionPatch,
              "TSEP_VERSION_* in tsep.h differ from project(VERSION) in CMakeLists.txt");
static_assert(TSEP_ABI_VERSION == tsep::kAbiVersion,
              "TSEP_ABI_VERSION in tsep.h differs from TSEP_ABI_VERSION in CMakeLists.txt");

namespace tsep::capi {
namespace {

// The message of the last failed call on this thread. It is kept (not cleared) by successful
// calls, so a caller can still read it after cleaning up; docs/capi.md says so.
thread_local std::string t_message;
thread_local const char* t_message_ptr = "";

}  // namespace

void set_last_error(std::string_view message) noexcept {
  try {
    // One line, whatever the message carries (tsep/error.hpp).
    t_message = tsep::one_line(std::string(message));
    t_message_ptr = t_message.c_str();
  } catch (...) {
    t_message_ptr = "out of memory (while recording an error message)";
  }
}

int32_t fail(int32_t status, std::string_view message) noexcept {
  set_last_error(message);
  return status;
}

int32_t status_from_current_exception() noexcept {
  try {
    throw;
  } catch (const tsep::BadInputError& e) {
    return fail(TSEP_ERROR_BAD_INPUT, e.what());
  } catch (const tsep::IoError& e) {
    return fail(TSEP_ERROR_IO, e.what());
  } catch (const tsep::UnsupportedError& e) {
    return fail(TSEP_ERROR_UNSUPPORTED, e.what());
  } catch (const tsep::InternalError& e) {
    return fail(TSEP_ERROR_INTERNAL, std::string("internal error: ") + e.what());
  } catch (const std::bad_alloc&) {
    return fail(TSEP_ERROR_OUT_OF_MEMORY, "out of memory");
  } catch (const std::invalid_argument& e) {
    return fail(TSEP_ERROR_INVALID_ARGUMENT, e.what());
  } catch (const std::exception& e) {
    return fail(TSEP_ERROR_INTERNAL, std::string("internal error: ") + e.what());
  } catch (...) {
    return fail(TSEP_ERROR_INTERNAL, "internal error: unknown exception");
  }
}

void require(bool condition, const char* function, const char* what) {
  if (!condition) throw std::invalid_argument(std::string(function) + ": " + what);
}

int32_t copy_text(size_t* length, char* buffer, size_t capacity, std::string_view text,
                  const char* function) {
  require(length != nullptr, function, "length is NULL");
  *length = text.size();
  if (buffer == nullptr) return TSEP_OK;
  if (capacity < text.size() + 1) {
    return fail(TSEP_ERROR_BUFFER_TOO_SMALL, std::string(function) + ": capacity " +
                                                 std::to_string(capacity) + " is below the " +
                                                 std::to_string(text.size() + 1) +
                                                 " bytes needed (length + NUL)");
  }
  text.copy(buffer, text.size());
  buffer[text.size()] = '\0';
  return TSEP_OK;
}

}  // namespace tsep::capi

extern "C" {

const char* tsep_version(void) { return tsep::kVersionString; }

int32_t tsep_abi_version(void) { return tsep::kAbiVersion; }

const char* tsep_status_string(int32_t status) {
  switch (status) {
    case TSEP_OK:
      return "ok";
    case TSEP_ERROR_INVALID_ARGUMENT:
      return "invalid argument";
    case TSEP_ERROR_STRUCT_SIZE:
      return "options struct_size too small or not initialised";
    case TSEP_ERROR_OUT_OF_MEMORY:
      return "out of memory";
    case TSEP_ERROR_BAD_INPUT:
      return "bad input";
    case TSEP_ERROR_IO:
      return "file missing or unreadable";
    case TSEP_ERROR_BUFFER_TOO_SMALL:
      return "buffer too small";
    case TSEP_ERROR_INTERNAL:
      return "internal error";
    case TSEP_ERROR_UNSUPPORTED:
      return "not supported by this version";
    default:
      return "unknown status code";
  }
}

const char* tsep_last_error_message(void) { return tsep::capi::t_message_ptr; }

}  // extern "C"
