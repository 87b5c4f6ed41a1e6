// Image (paper Appendix F): a container for an image — the pattern of a pattern fill
// (RenderAPI.getParameter(kpsPattern)) or one a scriptal loads itself. The pixels stay in C++
// (the runtime's ImageLibrary, render/image_library.h); an Image holds its library id, its size
// and its two blend parameters (render/image_blending.h):
// - kpsColorBlendMode (default kpsBlendMultiply): how the RenderAPI's current fill colour tints
//   the image's pixels (Color(kFillColor, r, g, b) before render; white leaves it unchanged);
// - kpsPatternBlendMode (default kpsBlendNormal): how the placed image composites onto the layer.
// Conventions:
// - new Image(file) / load(file) read PNG (8- or 16-bit) or TGA, relative to the scriptal;
//   save(file) writes 8-bit PNG or TGA. load returns the image.
// - getSize() and getParameter(kpsSize) return a new Vector2(width, height) in pixels (a copy:
//   scripts change it, e.g. patternSize.x += spacing).
// - render(api) draws the image CENTRED on the api's current origin, one pixel per unit, columns
//   along local +x and rows along local +y (upright in the y-down scene of a pattern fill), as
//   Photoshop places patterns: its own brick fill translates by half the pattern size before
//   rotating. It sends the image's blend parameters first; they stay set in the api afterwards.
(function () {
  "use strict";

  var emitImage = __decoEmitImage, RenderAPIObject = __decoRenderAPIObject;

  function blendMode(value, method) {
    var mode = __decoConstant(value, method);
    if (!(mode >= kpsBlendNormal && mode <= kpsBlendDivide) || mode !== Math.floor(mode))
      throw new TypeError(method + ": " + String(value) + " is not a blend mode (kpsBlendNormal … kpsBlendDivide)");
    return mode;
  }

  function Image(file) {
    this.__id = -1;
    this.__width = 0;
    this.__height = 0;
    this.__colorBlend = kpsBlendMultiply;
    this.__patternBlend = kpsBlendNormal;
    if (file !== undefined) this.load(file);
  }
  var proto = Image.prototype;

  proto.load = function (file) {
    if (typeof file !== "string") throw new TypeError("Image.load takes a file name (a string)");
    var loaded = __native.imageLoad(file);
    this.__id = loaded[0];
    this.__width = loaded[1];
    this.__height = loaded[2];
    return this;
  };
  proto.save = function (file) {
    if (this.__id < 0) throw new TypeError("Image.save: no image loaded");
    __native.imageSave(this.__id, String(file));
  };
  proto.getSize = function () { return new Vector2(this.__width, this.__height); };

  proto.getParameter = function (type) {
    var key = __decoConstant(type, "Image.getParameter");
    if (key === kpsSize) return this.getSize();
    if (key === kpsColorBlendMode) return this.__colorBlend;
    if (key === kpsPatternBlendMode) return this.__patternBlend;
    throw new TypeError("Image.getParameter: " + String(type) + " is not an Image parameter (kpsSize, kpsColorBlendMode, kpsPatternBlendMode)");
  };
  proto.setParameter = function (type, value) {
    var key = __decoConstant(type, "Image.setParameter");
    if (key === kpsColorBlendMode) this.__colorBlend = blendMode(value, "Image.setParameter(kpsColorBlendMode)");
    else if (key === kpsPatternBlendMode) this.__patternBlend = blendMode(value, "Image.setParameter(kpsPatternBlendMode)");
    else if (key === kpsSize) throw new TypeError("Image.setParameter: kpsSize is read-only (scale the RenderAPI to draw the image larger)");
    else throw new TypeError("Image.setParameter: " + String(type) + " is not an Image parameter (kpsColorBlendMode, kpsPatternBlendMode)");
  };

  proto.render = function (api) {
    if (!(api instanceof RenderAPIObject)) throw new TypeError("Image.render takes a RenderAPI");
    if (this.__id < 0) throw new TypeError("Image.render: no image loaded");
    api.setParameter(kpsColorBlendMode, this.__colorBlend);
    api.setParameter(kpsPatternBlendMode, this.__patternBlend);
    api.pushMatrix();
    api.translateRel(-this.__width / 2, -this.__height / 2);
    emitImage(api, this.__id);
    api.popMatrix();
  };

  // An Image over an image the host put in the library (the pattern of a fill).
  globalThis.__decoLibraryImage = function (id, width, height) {
    var image = new Image();
    image.__id = id;
    image.__width = width;
    image.__height = height;
    return image;
  };
  globalThis.Image = Image;
})();
