// micro: times micro-operations of the JS prelude (operators.js, vector.js, frame.js,
// render_api.js) in plain JavaScriptCore, next to the same loops written in plain JS.
// Built by bench/prelude/run (not part of the CMake build).
//
//   micro --prelude DIR --bench bench.js --acorn acorn.js --rewrite rewrite.js
//         [--shared] [--wall] [--runs N] [--filter SUBSTRING]
//
// Every benchmark runs in a fresh global context (its own VM) by default, so the type profiles
// of one benchmark do not leak into the next; --shared runs all of them in one context after
// warming every one of them first (the prelude's functions then see every shape, as in a
// scriptal that mixes numbers, vectors of all sizes and frames).
// Output: one line per benchmark, tab-separated: name, prelude ns/iter, plain ns/iter.
#include <JavaScriptCore/JavaScript.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/constants.h"
#include "render/command_ops.h"

namespace {

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::fprintf(stderr, "micro: cannot read %s\n", path.c_str());
    std::exit(2);
  }
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string toString(JSContextRef ctx, JSValueRef v) {
  JSStringRef s = JSValueToStringCopy(ctx, v, nullptr);
  if (!s) return "<unprintable>";
  size_t n = JSStringGetMaximumUTF8CStringSize(s);
  std::string out(n, '\0');
  out.resize(JSStringGetUTF8CString(s, out.data(), n) - 1);
  JSStringRelease(s);
  return out;
}

JSValueRef eval(JSContextRef ctx, const std::string& code, const std::string& name) {
  JSStringRef src = JSStringCreateWithUTF8CString(code.c_str());
  JSStringRef url = JSStringCreateWithUTF8CString(name.c_str());
  JSValueRef exception = nullptr;
  JSValueRef r = JSEvaluateScript(ctx, src, nullptr, url, 1, &exception);
  JSStringRelease(src);
  JSStringRelease(url);
  if (exception) {
    std::fprintf(stderr, "micro: %s: %s\n", name.c_str(), toString(ctx, exception).c_str());
    std::exit(1);
  }
  return r;
}

// The clock of __now(): the CPU time of this thread by default (on a loaded machine it does not
// count the time the thread waits for a core; the JIT and the GC's helper threads run on other
// threads), the wall clock with --wall.
bool useWallClock = false;

JSValueRef now(JSContextRef ctx, JSObjectRef, JSObjectRef, size_t, const JSValueRef[], JSValueRef*) {
  if (useWallClock) {
    auto t = std::chrono::steady_clock::now().time_since_epoch();
    return JSValueMakeNumber(ctx, static_cast<double>(std::chrono::duration_cast<std::chrono::nanoseconds>(t).count()));
  }
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return JSValueMakeNumber(ctx, static_cast<double>(t.tv_sec) * 1e9 + static_cast<double>(t.tv_nsec));
}

JSValueRef print(JSContextRef ctx, JSObjectRef, JSObjectRef, size_t argc, const JSValueRef argv[], JSValueRef*) {
  std::string line;
  for (size_t i = 0; i < argc; ++i) line += (i ? " " : "") + toString(ctx, argv[i]);
  std::fprintf(stderr, "%s\n", line.c_str());
  return JSValueMakeUndefined(ctx);
}

void setFunction(JSContextRef ctx, const char* name, JSObjectCallAsFunctionCallback f) {
  JSStringRef n = JSStringCreateWithUTF8CString(name);
  JSObjectSetProperty(ctx, JSContextGetGlobalObject(ctx), n, JSObjectMakeFunctionWithCallback(ctx, n, f),
                      kJSPropertyAttributeNone, nullptr);
  JSStringRelease(n);
}

struct Options {
  std::string prelude, bench, acorn, rewrite, filter;
  bool shared = false;
  int runs = 5;
};

// A context with the host globals the prelude expects, the prelude, the rewriter and bench.js.
JSGlobalContextRef makeContext(const std::vector<std::pair<std::string, std::string>>& files) {
  JSGlobalContextRef ctx = JSGlobalContextCreate(nullptr);
  setFunction(ctx, "__now", now);
  setFunction(ctx, "print", print);
  eval(ctx,
       "var __decoCmd = new Float64Array(65536), __decoCmdHead = new Int32Array(4), __decoCmdStrings = [];\n"
       "var __native = { flush() { __decoCmdHead[0] = 0; __decoCmdHead[1] = 0; __decoCmdHead[3] = 0; } };\n"
       "var kRenderAPIname = 4;\n"
       "var __decoBudget = 1000000;\n"
       "function __decoRunaway(line) { __decoBudget = 1000000; }\n",
       "host");
  std::string ops = "var __decoOp = {";  // as ScriptRuntime::boot defines it
  for (const deco::OpInfo& op : deco::kCommandOps) ops += std::string(op.name) + ": " + std::to_string(op.value) + ", ";
  eval(ctx, ops + "};\n", "host");
  std::string constants;  // the named constants, as ScriptRuntime::boot defines them
  for (const deco::NamedConstant& c : deco::namedConstants()) constants += "var " + std::string(c.name) + " = " + std::to_string(c.value) + ";\n";
  eval(ctx, constants, "host");
  for (const auto& [name, code] : files) eval(ctx, code, name);
  return ctx;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "micro: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--prelude") o.prelude = next();
    else if (a == "--bench") o.bench = next();
    else if (a == "--acorn") o.acorn = next();
    else if (a == "--rewrite") o.rewrite = next();
    else if (a == "--filter") o.filter = next();
    else if (a == "--runs") o.runs = std::atoi(next().c_str());
    else if (a == "--shared") o.shared = true;
    else if (a == "--wall") useWallClock = true;
    else {
      std::fprintf(stderr, "micro: unknown argument %s\n", a.c_str());
      return 2;
    }
  }
  if (o.prelude.empty() || o.bench.empty() || o.acorn.empty() || o.rewrite.empty()) {
    std::fprintf(stderr, "usage: micro --prelude DIR --bench bench.js --acorn acorn.js --rewrite rewrite.js [--shared] [--wall] [--runs N] [--filter S]\n");
    return 2;
  }
  std::vector<std::pair<std::string, std::string>> files;
  files.emplace_back("acorn.js", readFile(o.acorn));
  files.emplace_back("rewrite.js", readFile(o.rewrite));
  for (const char* f : {"operators.js", "vector.js", "frame.js", "render_api.js"})
    files.emplace_back(f, readFile(o.prelude + "/" + f));
  files.emplace_back("bench.js", readFile(o.bench));

  std::string filter = "\"" + o.filter + "\"";  // as a JS string literal (no quotes in filters)
  std::string runs = std::to_string(o.runs);

  JSGlobalContextRef ctx = makeContext(files);
  int count = static_cast<int>(JSValueToNumber(ctx, eval(ctx, "__benchSelect(" + filter + ").length", "count"), nullptr));
  if (o.shared) {
    eval(ctx, "__benchWarmAll(__benchSelect(" + filter + "))", "warm");
    for (int i = 0; i < count; ++i) {
      std::printf("%s\n", toString(ctx, eval(ctx, "__benchRun(__benchSelect(" + filter + ")[" + std::to_string(i) + "], " + runs + ")", "run")).c_str());
      std::fflush(stdout);
    }
    JSGlobalContextRelease(ctx);
    return 0;
  }
  JSGlobalContextRelease(ctx);
  for (int i = 0; i < count; ++i) {
    JSGlobalContextRef c = makeContext(files);
    std::printf("%s\n", toString(c, eval(c, "__benchRun(__benchSelect(" + filter + ")[" + std::to_string(i) + "], " + runs + ")", "run")).c_str());
    std::fflush(stdout);
    JSGlobalContextRelease(c);
  }
  return 0;
}
