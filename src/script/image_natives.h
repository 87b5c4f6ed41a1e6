// The natives behind the Image object (paper Appendix F; src/script/js/image.js), installed on
// `__native` by installNatives. Images live in the runtime's ImageLibrary
// (ScriptRuntime::images, render/image_library.h) and JS refers to them by library id:
// - imageLoad(name): loads a PNG (8 or 16 bits) or TGA file, resolved against the scriptal
//   (ScriptRuntime::resolve), into the library; returns [id, width, height].
// - imageSave(id, name): writes image `id` as 8-bit PNG or TGA (by the extension), resolved
//   against the scriptal, atomically (a failed save leaves no file).
// Errors (missing, corrupt or too large file, unknown extension, unknown id) become JS
// exceptions naming the file.
#pragma once

#include <JavaScriptCore/JavaScript.h>

namespace deco {

void installImageNatives(JSContextRef ctx, JSObjectRef natives);

}  // namespace deco
