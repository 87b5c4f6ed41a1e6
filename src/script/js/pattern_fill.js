// Pattern-fill mode (docs/scriptal-api.md "Photoshop pattern-fill mode", paper Section 9.3): what
// the global RenderAPI answers when a host fills an area with a pattern (deco fill;
// src/script/pattern_fill.h calls __decoEnterPatternFill before the scriptal loads).
// Conventions:
// - The scene is the fill area in pixels, y DOWN, origin at the area's top-left corner: the area
//   is 0…kpsSize, and a pixel (x, y) of the result is the scene point (x + ½, y + ½). kpsOrigin
//   is where that corner sits in the document (--origin), so scripts can align their tiling
//   across neighbouring selections (outputOrigin % patternSize). Modules draw in the same scene.
// - getParameter answers fresh copies (scripts change what they get): kpsSize and kpsOrigin,
//   kpsVisibleSize and kpsVisibleOrigin (the whole area is visible: the same values) as Vector2;
//   kpsPattern the pattern, an Image (image.js; the same object every time); kpsSelectedPaths an
//   array of Geometry (--paths, in scene coordinates; [] when none); kpsForegroundColor
//   {r, g, b} in [0, 1]; kpsUseOpenGL 0; kUpdatedBoundingBox [Vector2 min, Vector2 max] of the
//   area being filled. setParameter(kpsPixelCoverage, estimate) (for a progress bar) is
//   accepted and has no effect.
// - The globals that the run(api, parameters, scale) style reads exist even in a script that
//   does not include "_Deco Menu.jsx" (menu.js sets them for those that do): restart (false: a
//   headless fill never asks a running script to start over) and previewParameters (null: a
//   fill is never a preview); skipRun stays undefined, so the script calls run itself.
(function () {
  "use strict";

  var answers = __decoRenderAPIAnswers;

  globalThis.__decoEnterPatternFill = function (area, pattern, paths) {
    var width = area[0], height = area[1], ox = area[2], oy = area[3];
    var foreground = { r: area[4], g: area[5], b: area[6] };
    var patternImage = __decoLibraryImage(pattern[0], pattern[1], pattern[2]);
    var selected = [];
    for (var k = 0; k < paths.length; k++) selected.push(Engine.loadGeometry(paths[k]));

    answers[kpsSize] = answers[kpsVisibleSize] = function () { return new Vector2(width, height); };
    answers[kpsOrigin] = answers[kpsVisibleOrigin] = function () { return new Vector2(ox, oy); };
    answers[kpsPattern] = function () { return patternImage; };
    answers[kpsSelectedPaths] = function () { return selected.slice(); };
    answers[kpsForegroundColor] = function () { return { r: foreground.r, g: foreground.g, b: foreground.b }; };
    answers[kpsUseOpenGL] = function () { return 0; };
    answers[kRenderAPIname] = function () { return "OpenDeco"; };  // not Flash: no timeline
    answers[kUpdatedBoundingBox] = function () { return [new Vector2(0, 0), new Vector2(width, height)]; };

    if (globalThis.restart === undefined) globalThis.restart = false;
    if (globalThis.previewParameters === undefined) globalThis.previewParameters = null;
  };
})();
