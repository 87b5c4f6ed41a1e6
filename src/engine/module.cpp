#include "engine/module.h"

namespace deco {

CallResult NativeModule::render(RenderAPI& api, const RenderCall& call) {
  bool framed = call.applyFrame && frame;
  if (framed) {
    api.pushMatrix();
    api.multMatrix(*frame);
  }
  CallResult result = draw(api, call);
  if (framed) api.popMatrix();
  return result;
}

}  // namespace deco
