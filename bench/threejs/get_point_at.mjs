// The three.js side of the comparison with bench_threejs_driver (README.md beside this file):
// N uniform-speed positions CatmullRomCurve3.getPointAt(k / (N - 1), target), k = 0 .. N-1, on the
// points of a JSON file ([[x, y, z], ...]), centripetal, open, three's default arcLengthDivisions
// (200), one reused target vector; prints N and the checksum (sum of x + y + z).
//
//   node get_point_at.mjs POINTS.json [N]          N defaults to 10,000,000
//
// three is imported from THREEJS_PREFIX/node_modules/three when THREEJS_PREFIX is set (the
// directory given to `npm install --prefix`), else as the bare module 'three'.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';

const prefix = process.env.THREEJS_PREFIX;
const THREE = await import(
  prefix ? pathToFileURL(join(prefix, 'node_modules', 'three', 'build', 'three.module.js')).href : 'three');

const [file, nText = '10000000'] = process.argv.slice(2);
if (!file) {
  console.error('usage: node get_point_at.mjs POINTS.json [N]');
  process.exit(2);
}
const n = Number(nText);
if (!Number.isInteger(n) || n < 1) {
  console.error(`bad N: ${nText}`);
  process.exit(2);
}

const points = JSON.parse(readFileSync(file, 'utf8')).map(([x, y, z]) => new THREE.Vector3(x, y, z));
const curve = new THREE.CatmullRomCurve3(points, false, 'centripetal');
const target = new THREE.Vector3();
const last = n > 1 ? n - 1 : 1;
let sum = 0;
for (let k = 0; k < n; k++) {
  curve.getPointAt(k / last, target);
  sum += target.x + target.y + target.z;
}
console.log(`N ${n}`);
console.log(`checksum ${sum.toPrecision(17)}`);
console.log(`three r${THREE.REVISION} length ${curve.getLength().toPrecision(17)}`);
