// An EnvironmentHost for tests that drive environments without a scriptal: callbacks are
// logged as "call <method>" and answer nothing; random() steps a fixed sequence.
#pragma once

#include <string>
#include <vector>

#include "deco/environment.h"

namespace deco::test {

class NullHost : public EnvironmentHost {
 public:
  std::vector<std::string>* calls = nullptr;

  Variant call(const Callback& callback, const Args&) override {
    if (calls) calls->push_back("call " + callback.method);
    return {};
  }
  void removeModule(ModuleId) override {}
  bool containsModule(ModuleId) const override { return false; }
  double random() override { return 0.5; }
  std::optional<std::pair<Vector3, Vector3>> sceneBounds() const override { return std::nullopt; }
  void log(LogLevel, const std::string&) override {}
  std::string resolve(const std::string& name) const override { return name; }
};

}  // namespace deco::test
