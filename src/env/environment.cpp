// The out-of-line parts of the environment SDK (include/deco/environment.h): replaying a
// Geometry's calls and the argument helpers of query implementations.
#include "deco/environment.h"

#include <string>

#include "render/command_list.h"

namespace deco {
namespace {

const Variant& argument(const Args& args, size_t i, const char* method, const char* expected) {
  if (i >= args.size())
    throw EnvironmentError(std::string(method) + ": argument " + std::to_string(i + 1) + " (" + expected +
                           ") is missing");
  return args[i];
}

[[noreturn]] void wrongKind(size_t i, const char* method, const char* expected) {
  throw EnvironmentError(std::string(method) + ": argument " + std::to_string(i + 1) + " must be " + expected);
}

}  // namespace

void renderGeometry(const GeometryRef& geometry, RenderAPI& api) {
  if (geometry.calls) replay(*geometry.calls, api);
}

double numberArg(const Args& args, size_t i, const char* method) {
  const Variant& v = argument(args, i, method, "a number");
  if (const double* d = v.get<double>()) return *d;
  if (const bool* b = v.get<bool>()) return *b ? 1 : 0;
  wrongKind(i, method, "a number");
}

const std::string& stringArg(const Args& args, size_t i, const char* method) {
  const Variant& v = argument(args, i, method, "a string");
  if (const std::string* s = v.get<std::string>()) return *s;
  wrongKind(i, method, "a string");
}

Vector3 vectorArg(const Args& args, size_t i, const char* method) {
  const Variant& v = argument(args, i, method, "a vector");
  if (const VectorValue* vec = v.get<VectorValue>()) return vec->xyz();
  wrongKind(i, method, "a vector");
}

ModuleId moduleArg(const Args& args, size_t i, const char* method) {
  const Variant& v = argument(args, i, method, "a module");
  if (const ModuleRef* m = v.get<ModuleRef>()) return m->id;
  wrongKind(i, method, "a module");
}

}  // namespace deco
