// AtScopeExit: runs a function when the scope ends, also when an exception leaves it (restoring
// state around a call into a module or into JS that may throw).
#pragma once

namespace deco {

template <class F>
struct AtScopeExit {
  F f;
  ~AtScopeExit() { f(); }
};
template <class F>
AtScopeExit(F) -> AtScopeExit<F>;

}  // namespace deco
