// Fuzz target: a scriptal's bytes → the operator rewrite (acorn inside JavaScriptCore) → JSC runs
// the top level, in a fresh Engine and ScriptRuntime per input with a short step budget — the
// path of `deco check`. ScriptError (syntax errors, exceptions, runaways), EngineError and
// InputError are the documented refusals; anything else is a finding. Run in a scratch folder
// (scripts/fuzz does): a scriptal may write files.
//
// Every input's runtime is made in one JavaScriptCore context group (RuntimeOptions::
// contextGroup): each still gets a context of its own (its own global object and prelude, so no
// input sees what another left), but the VM and its cache of the prelude's compiled code are
// made once, which is most of a runtime's boot.
#include <JavaScriptCore/JavaScript.h>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "engine/engine.h"
#include "script/runtime.h"
#include "script/script_error.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const JSContextGroupRef group = JSContextGroupCreate();  // for the whole run
  deco::Engine engine(deco::EngineLimits{100'000});
  deco::RuntimeOptions options;
  options.stepTimeLimitSeconds = 1;
  options.log = [](deco::LogLevel, const std::string&) {};
  options.contextGroup = group;
  deco::ScriptRuntime runtime(engine, options);
  // What Image.render drew, held as a host's scene holds it (and, released here, the copy of the
  // shared_ptr release code the VM's teardown runs: fuzz/CMakeLists.txt says why it matters).
  std::shared_ptr<deco::ImageLibrary> images = runtime.imageLibrary();
  try {
    runtime.evaluate(std::string(reinterpret_cast<const char*>(data), size), "fuzz.js");
  } catch (const deco::ScriptError&) {
  } catch (const deco::EngineError&) {
  } catch (const deco::InputError&) {
  }
  return 0;
}
