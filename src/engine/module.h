// Module: one part of the modelled structure (paper Section 4.1). The engine calls produce in
// the produce pass and render in the render pass; each returns whether it wants to be called
// again. A scriptal's JS object is one implementation (src/script/script_module.h), a C++
// class deriving from NativeModule is another; the engine sees only this interface.
#pragma once

#include <optional>
#include <span>
#include <string>

#include "core/frame.h"
#include "render/render_api.h"

namespace deco {

class Engine;
class ModuleBatcher;

enum class CallResult { CallAgain, DontCallAgain };

struct RenderCall {
  bool applyFrame = true;      // push and apply the module's frame around its drawing
  bool byEnvironment = false;  // rendering into an environment: a bounding shape is enough
};

class Module {
 public:
  virtual ~Module() = default;

  virtual bool hasProduce() const = 0;
  virtual bool hasRender() const = 0;
  virtual CallResult produce(Engine& engine) = 0;
  // Draws into `api`. When call.applyFrame is set and the module has a frame, the drawing is
  // wrapped in pushMatrix / multMatrix(frame) / popMatrix — and nothing else is pushed, so
  // other RenderAPI state carries over to the next module (Listing 2's brackets rely on it).
  virtual CallResult render(RenderAPI& api, const RenderCall& call) = 0;
  // The environment pass: environment<Name>(engine, environment) for the engine's environment
  // number `environment` (Engine::environment). DontCallAgain (the default, for modules that
  // have no such method) stops the calls for that environment.
  virtual CallResult environment(Engine& engine, size_t environment) {
    (void)engine, (void)environment;
    return CallResult::DontCallAgain;
  }
  // A name for messages, e.g. the constructor's name.
  virtual std::string name() const = 0;
  // Modules that can be called many at a time return their batcher (see below).
  virtual ModuleBatcher* batcher() { return nullptr; }
};

// Where a batch of renders draws: the engine opens item k (beginModule, the saved-calls tee)
// and closes it with the result of its render. A batcher whose modules' calls arrive already
// recorded (CommandList encoding) hands them over with itemCalls instead of drawing into the
// RenderAPI that beginItem returns — copied, not replayed.
class RenderBatchSink {
 public:
  virtual ~RenderBatchSink() = default;
  virtual RenderAPI& beginItem(size_t k) = 0;
  virtual void itemCalls(size_t k, std::span<const double> calls, std::span<const std::string> table) = 0;
  virtual void endItem(size_t k, CallResult result) = 0;
};

// ModuleBatcher: calls one method of many modules in one go — for a scriptal's modules, one
// call into JavaScript per batch instead of one per module (each crossing costs ~1 µs). The
// engine hands it a run of consecutive modules that share the batcher. It calls them in
// order and stops after the module during whose call the engine's pending work may have
// changed (Engine::breakBatch: a module removed, a parameter set, stopPass). Both methods
// write results[k] for each module called and return how many were called; if a call throws,
// results before it are valid and `called` says how many.
class ModuleBatcher {
 public:
  virtual ~ModuleBatcher() = default;
  virtual void produceBatch(Engine& engine, std::span<Module* const> modules, std::span<CallResult> results,
                            size_t& called) = 0;
  virtual void renderBatch(std::span<Module* const> modules, std::span<const RenderCall> calls,
                           RenderBatchSink& sink, std::span<CallResult> results, size_t& called) = 0;
  // The environment pass for environment number `environment`; calls[k].applyFrame says whether
  // module k's frame is applied to the environment's transform around its call. The default
  // calls the first module only (the engine goes on with the others).
  virtual void environmentBatch(Engine& engine, size_t environment, std::span<Module* const> modules,
                                std::span<const RenderCall> calls, std::span<CallResult> results, size_t& called) {
    (void)calls;
    called = 0;
    if (modules.empty()) return;
    results[0] = modules[0]->environment(engine, environment);
    called = 1;
  }
};

// Base for modules written in C++: holds the optional frame and applies it.
class NativeModule : public Module {
 public:
  std::optional<Frame> frame;

  bool hasProduce() const override { return true; }
  bool hasRender() const override { return true; }
  CallResult produce(Engine&) override { return CallResult::DontCallAgain; }
  CallResult render(RenderAPI& api, const RenderCall& call) final;

 protected:
  virtual CallResult draw(RenderAPI& api, const RenderCall& call) {
    (void)api, (void)call;
    return CallResult::DontCallAgain;
  }
};

}  // namespace deco
