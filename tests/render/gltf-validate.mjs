// The glTF target against the Khronos glTF Validator (npm gltf-validator): `deco run` writes each
// 3D scriptal as .gltf and as .glb, and the validator must report zero errors (ctest
// gltf.validate). Usage: node tests/render/gltf-validate.mjs DECO OUTPUT_FOLDER
import { execFileSync } from "node:child_process";
import { mkdirSync, readFileSync } from "node:fs";
import { join } from "node:path";
import validator from "gltf-validator";

const [deco, artifacts] = process.argv.slice(2);
const out = join(artifacts, "gltf");
mkdirSync(out, { recursive: true });

const scriptals = [
  "scriptals/api/curve.js",
  "scriptals/api/gencylinder.js",
  "scriptals/api/light-material.js",
  "scriptals/api/frame3.js",
  "scriptals/paper/cga-box.js",
  "scriptals/3d/building.js",
  "tests/fixtures/scriptals/gencylinder-symmetry.js",
  "scriptals/3d/rose.js --steps 12",
  "scriptals/3d/streamers.js --events scriptals/3d/events/streamers.json",
];

let failed = 0;
for (const entry of scriptals) {
  const [scriptal, ...options] = entry.split(" ");  // a scriptal and the options it runs with
  for (const ext of ["gltf", "glb"]) {
    const file = join(out, scriptal.replace(/\W+/g, "-") + "." + ext);
    execFileSync(deco, ["run", scriptal, ...options, "--quiet", "-o", file], { stdio: "inherit" });
    const report = await validator.validateBytes(new Uint8Array(readFileSync(file)));
    const { numErrors, numWarnings } = report.issues;
    console.log(`${file}: ${numErrors} errors, ${numWarnings} warnings, ${report.info.totalTriangleCount} triangles`);
    for (const m of report.issues.messages)
      if (m.severity <= 1) console.log(`  ${m.severity === 0 ? "error" : "warning"} ${m.code} ${m.pointer ?? ""}: ${m.message}`);
    if (numErrors > 0) failed++;
  }
}
if (failed > 0) {
  console.error(`${failed} outputs have glTF errors`);
  process.exit(1);
}
