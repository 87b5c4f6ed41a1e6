#include "script/environment_natives.h"

#include <cstdlib>
#include <string>

#include "engine/menu.h"
#include "env/builtin_environments.h"
#include "env/environment_loader.h"
#include "script/environment_host.h"
#include "script/native_function.h"

namespace deco {
namespace {

using JSArgs = const JSValueRef*;

size_t environmentIndex(JSContextRef ctx, size_t argc, JSArgs argv) {
  double i = argc > 0 ? js::toNumber(ctx, argv[0]) : -1;
  if (!(i >= 0)) throw std::logic_error("internal error: an environment native without its environment");
  return static_cast<size_t>(i);
}

Args argumentsFrom(ScriptEnvironmentHost& host, size_t argc, JSArgs argv, size_t first) {
  Args args;
  for (size_t i = first; i < argc; ++i) args.push_back(host.fromJS(argv[i]));
  return args;
}

// Runs an environment's method, naming it in the error: "EnvironmentCollision.collides: …".
// Exceptions of scriptal code (a callback that threw) pass through as they are.
template <class F>
JSValueRef named(const Environment& env, const std::string& method, F&& body) {
  try {
    return body();
  } catch (const ThrownByScript&) {
    throw;
  } catch (const EngineError&) {
    throw;
  } catch (const std::exception& e) {
    std::string what = e.what();
    std::string prefix = env.objectName() + "." + method;
    throw EnvironmentError(what.starts_with(method + ":") ? env.objectName() + "." + what : prefix + ": " + what);
  }
}

struct Call {
  ScriptRuntime& rt;
  Environment& env;
  ScriptEnvironmentHost& host;
};
Call begin(JSContextRef ctx, JSObjectRef self, size_t argc, JSArgs argv) {
  ScriptRuntime& rt = runtimeOf(self);
  rt.syncBatch();
  rt.flushCommands();  // what was drawn into the environment so far arrives first
  return {rt, rt.engine().environment(environmentIndex(ctx, argc, argv)), rt.environmentHost()};
}

// Engine.addEnvironment(name, objectName, processEvents) → [number, method names…]
DECO_NATIVE(addEnvironment) {
  return guarded(ctx, self, exception, [&]() -> JSValueRef {
    ScriptRuntime& rt = runtimeOf(self);
    std::string name = argc > 0 ? js::toString(ctx, argv[0]) : "";
    std::string objectName = argc > 1 ? js::toString(ctx, argv[1]) : "";
    bool processEvents = argc > 2 && JSValueToBoolean(ctx, argv[2]);
    try {
      auto path = environmentSearchPath(rt.options().environmentFolders, std::getenv("DECO_ENV_PATH"));
      LoadedEnvironment loaded = loadEnvironment(name, objectName, rt.environmentHost(), path, builtinEnvironments());
      Environment& env = *loaded.environment;
      size_t index = rt.engine().addEnvironment(std::move(loaded.environment), std::move(loaded.library), processEvents);
      js::ArrayBuilder items(ctx);
      items.push(JSValueMakeNumber(ctx, static_cast<double>(index)));
      for (const auto& method : env.methods()) items.push(js::makeString(ctx, method.first));
      return static_cast<JSValueRef>(items.array());
    } catch (const EnvironmentError& e) {
      throw EnvironmentError(std::string("Engine.addEnvironment: ") + e.what());
    }
  });
}

// query(index, params…) → the answer (Section 6.1).
DECO_NATIVE(environmentQuery) {
  return guarded(ctx, self, exception, [&] {
    Call c = begin(ctx, self, argc, argv);
    return named(c.env, "query", [&] { return c.host.answer(c.env.query(argumentsFrom(c.host, argc, argv, 1))); });
  });
}

DECO_NATIVE(environmentSend) {
  return guarded(ctx, self, exception, [&] {
    Call c = begin(ctx, self, argc, argv);
    return named(c.env, "send", [&] {
      c.env.send(argumentsFrom(c.host, argc, argv, 1));
      return JSValueMakeUndefined(ctx);
    });
  });
}

// delayedQuery(index, envParams, object, methodName, methodParams…); envParams is an array of
// parameters or a single one.
DECO_NATIVE(environmentDelayedQuery) {
  return guarded(ctx, self, exception, [&] {
    Call c = begin(ctx, self, argc, argv);
    return named(c.env, "delayedQuery", [&] {
      if (argc < 4 || !JSValueIsObject(ctx, argv[2]) || !JSValueIsString(ctx, argv[3]))
        throw EnvironmentError("takes (envParams, object, methodName, methodParams…)");
      Variant params = c.host.fromJS(argv[1]);
      Args input;
      if (auto* list = params.get<Args>()) input = *list;
      else if (!params.isNull()) input.push_back(params);
      Callback callback{c.host.objectRef(argv[2]), js::toString(ctx, argv[3]), argumentsFrom(c.host, argc, argv, 4)};
      c.env.delayedQuery(input, callback);
      return JSValueMakeUndefined(ctx);
    });
  });
}

// method(index, k, params…): the environment's k-th registered method.
DECO_NATIVE(environmentMethod) {
  return guarded(ctx, self, exception, [&] {
    Call c = begin(ctx, self, argc, argv);
    size_t k = argc > 1 ? static_cast<size_t>(js::toNumber(ctx, argv[1])) : c.env.methods().size();
    if (k >= c.env.methods().size()) throw std::logic_error("internal error: no such environment method");
    const auto& method = c.env.methods()[k];  // (name, function): clang 14 cannot capture a structured binding
    return named(c.env, method.first, [&] { return c.host.answer(method.second(argumentsFrom(c.host, argc, argv, 2))); });
  });
}

// getMenu(index) → [{type, name, label, unit, value, min, max, step, choices, precision}…]
DECO_NATIVE(environmentMenu) {
  return guarded(ctx, self, exception, [&] {
    Call c = begin(ctx, self, argc, argv);
    return named(c.env, "getMenu", [&] {
      js::ArrayBuilder items(ctx);
      for (const MenuItem& item : c.env.menu()) {
        JSObjectRef o = JSObjectMake(ctx, nullptr, nullptr);
        js::setProperty(ctx, o, "type", js::makeString(ctx, menuItemTypeName(item.type)));
        js::setProperty(ctx, o, "name", js::makeString(ctx, item.name));
        js::setProperty(ctx, o, "label", js::makeString(ctx, item.label));
        js::setProperty(ctx, o, "unit", js::makeString(ctx, item.unit));
        js::setProperty(ctx, o, "value", c.host.toJS(item.value));
        js::setProperty(ctx, o, "min", c.host.toJS(item.minimum));
        js::setProperty(ctx, o, "max", c.host.toJS(item.maximum));
        js::setProperty(ctx, o, "step", c.host.toJS(item.step));
        js::ArrayBuilder choices(ctx);
        for (const std::string& choice : item.choices) choices.push(js::makeString(ctx, choice));
        js::setProperty(ctx, o, "choices", choices.array());
        js::setProperty(ctx, o, "precision", JSValueMakeNumber(ctx, item.precision));
        items.push(o);
      }
      return static_cast<JSValueRef>(items.array());
    });
  });
}

// setParamValue(index, name, value) → whether the environment took it.
DECO_NATIVE(environmentSetParamValue) {
  return guarded(ctx, self, exception, [&] {
    Call c = begin(ctx, self, argc, argv);
    return named(c.env, "setParamValue", [&] {
      std::string name = argc > 1 ? js::toString(ctx, argv[1]) : "";
      Variant value = argc > 2 ? c.host.fromJS(argv[2]) : Variant();
      return JSValueMakeBoolean(ctx, c.env.setParamValue(name, value));
    });
  });
}

}  // namespace

void installEnvironmentNatives(JSContextRef ctx, JSObjectRef natives) {
  static constexpr NativeEntry kNatives[] = {
      {"addEnvironment", addEnvironment},
      {"environmentQuery", environmentQuery},
      {"environmentSend", environmentSend},
      {"environmentDelayedQuery", environmentDelayedQuery},
      {"environmentMethod", environmentMethod},
      {"environmentMenu", environmentMenu},
      {"environmentSetParamValue", environmentSetParamValue},
  };
  addNatives(ctx, natives, kNatives);
}

}  // namespace deco
