/**
 * npm run shot -- --scene dam-break --time 0.4 --view final --out shot.png   (or --steps 300)
 *                 [--width 1280 --height 720] [--yaw 0.4 --pitch 0.3 --distance 0.5 --fov 0.8]
 *                 [--<any parameter> value, e.g. --particles 32768 --k 400] [--export particles.ply|.csv|.vtp] [--gpu]
 * npm run shot -- --video clip.webm --time 2 [--fps 30] [the options above]
 *
 * Renders a still headless (PNG, or JPEG where --out ends in .jpg) (SwiftShader unless --gpu), deterministically: seeded fill, a fixed
 * number of steps (--steps) or steps up to a simulated time (--time, in seconds of the GPU's clock,
 * ending within one step past it), then one frame. Parameters are the URL parameters, checked the
 * same way. --export also writes the last step's particles (PLY, CSV or VTK PolyData, by the
 * file's extension). --video records a clip of --time simulated seconds from the start instead,
 * frame-exact (src/app/video-recording.ts): frame i shows t = i/fps however long it took to make;
 * --out then writes its last frame only when given.
 */
import { writeFileSync } from 'node:fs';
import { PNG } from 'pngjs';
import { describeRange } from '../src/params/schema.ts';
import { checkValue, checkValues, isParamKey } from '../src/params/validate.ts';
import { sceneDefaults } from '../src/scenes/setup.ts';
import { parseArgs, withHeadlessPage } from '../bench/lib/headless.ts';
import type { ShotProgress, ShotRequest, ShotResult } from './browser/shot.ts';
import { PARTICLE_FILE_FORMATS, type ParticleFileFormat } from '../src/app/particle-files.ts';
import { RECORD_LIMITS } from '../src/app/video-recording.ts';

const TOOL_FLAGS = new Set(['steps', 'time', 'out', 'width', 'height', 'yaw', 'pitch', 'distance', 'fov', 'gpu', 'export', 'video', 'fps']);

function fail(message: string): never {
  console.error(`shot: ${message}`);
  process.exit(2);
}

const args = parseArgs(process.argv.slice(2));
const scene = checkValue('scene', args.get('scene') ?? 'dam-break');
if (!scene.ok) fail(scene.error.message);
// A solver given on the command line brings its defaults (its largest dt), as on the page (src/app/launch.ts).
const solver = args.has('solver') ? checkValue('solver', args.get('solver')) : undefined;
if (solver && !solver.ok) fail(solver.error.message);
const values = { ...sceneDefaults(scene.value, solver?.ok ? solver.value : undefined), paused: true };
const given = checkValues([...args].filter(([flag]) => !TOOL_FLAGS.has(flag) && flag !== 'scene').map(([flag, raw]) => [flag, raw === true ? 'true' : raw] as const));
if (given.errors.length > 0) fail(given.errors.map((e) => (isParamKey(e.key) ? e.message : `--${e.key}: ${e.message} Tool options: ${[...TOOL_FLAGS].join(', ')}.`)).join(' '));
Object.assign(values, given.values);
const number = (flag: string, fallback: number, min: number, max: number, integer = false) => {
  const raw = args.get(flag);
  if (raw === undefined) return fallback;
  const v = Number(raw);
  if (!Number.isFinite(v) || v < min || v > max || (integer && !Number.isInteger(v))) fail(`--${flag} ${String(raw)} must be ${integer ? 'a whole number ' : ''}in ${min} … ${max}`);
  return v;
};
const camera: ShotRequest['camera'] = {};
for (const flag of ['yaw', 'pitch', 'distance', 'fov'] as const) if (args.has(flag)) camera[flag] = number(flag, 0, -100, 100);
if (args.has('time') && args.has('steps')) fail('give --time or --steps, not both');
const time = args.has('time') ? number('time', 0, 0, 3600) : undefined;
const request: ShotRequest = {
  values,
  // With --time the step count is only a bound (a run that cannot reach the time still ends).
  steps: time !== undefined ? 10_000_000 : number('steps', 300, 0, 1_000_000, true),
  time,
  width: number('width', 1280, 16, 8192, true),
  height: number('height', 720, 16, 8192, true),
  camera,
};
const videoPath = args.has('video') ? String(args.get('video')) : undefined;
if (videoPath !== undefined) {
  if (!videoPath.endsWith('.webm')) fail(`--video ${videoPath}: the clip is WebM, so its name must end in .webm`);
  if (time === undefined) fail('--video needs --time, the clip\'s length in simulated seconds (it starts at t = 0)');
  if (args.has('steps')) fail('--video takes --time (the clip\'s length), not --steps');
  request.video = { fps: number('fps', 30, RECORD_LIMITS.fps.min, RECORD_LIMITS.fps.max, true) };
  if (time < RECORD_LIMITS.seconds.min || time > RECORD_LIMITS.seconds.max) fail(`--time ${time}: a clip is ${RECORD_LIMITS.seconds.min} … ${RECORD_LIMITS.seconds.max} s long`);
} else if (args.has('fps')) fail('--fps is for --video');
const out = args.has('out') || videoPath === undefined ? String(args.get('out') ?? 'shot.png') : undefined;
const exportPath = args.has('export') ? String(args.get('export')) : undefined;
if (exportPath !== undefined) {
  const format = exportPath.split('.').pop() as ParticleFileFormat;
  if (!PARTICLE_FILE_FORMATS.includes(format)) fail(`--export ${exportPath}: the file's extension names the format, one of ${PARTICLE_FILE_FORMATS.map((f) => `.${f}`).join(', ')}`);
  request.export = format;
}

// A poster or a still for a web page: JPEG at quality 0.88 is a tenth of the PNG, with no visible loss on the water.
const jpeg = out !== undefined && /\.jpe?g$/i.test(out);
if (jpeg) request.jpeg = 0.88;
const what = request.video ? `a clip of ${time} s at ${request.video.fps} fps` : time !== undefined ? `to t = ${time} s` : `${request.steps} steps`;
console.log(`shot: ${values.scene}, ${what}, view ${values.view}, ${request.width}×${request.height} → ${[videoPath, out].filter(Boolean).join(', ')}`);
console.log(`shot: parameters accept the URL names; e.g. --k takes ${describeRange('k')}`);
// The run advances in page calls of at most ADVANCE_S of stepping each, with progress, so that a
// long run on a slow machine never meets the browser protocol's timeout; a call that moves the
// clock and the step count not at all ends the run with the reason.
const ADVANCE_S = 20;
const SHOT_MODULE = '/scripts/browser/shot.ts';
const result = await withHeadlessPage({ pagePath: '/scripts/headless/page.html', gpu: args.has('gpu') }, async (call) => {
  let progress = await call<ShotProgress>(SHOT_MODULE, 'startShot', request);
  while (!progress.finished) {
    const before = progress;
    progress = await call<ShotProgress>(SHOT_MODULE, 'advanceShot', ADVANCE_S);
    if (!progress.finished && progress.steps === before.steps) fail(`the run stopped at step ${progress.steps}, t = ${progress.simTime} s: no step ran in ${ADVANCE_S} s`);
    if (!progress.finished && request.time !== undefined && progress.simTime <= before.simTime) fail(`the simulated time does not advance (t = ${progress.simTime} s after ${progress.steps} steps): the time step is 0 or the state is not finite`);
  }
  return call<ShotResult>(SHOT_MODULE, 'finishShot', null);
});
if (out !== undefined && jpeg && result.jpeg) writeFileSync(out, Buffer.from(result.jpeg, 'base64'));
else if (out !== undefined) {
  const png = new PNG({ width: request.width, height: request.height });
  png.data = Buffer.from(result.rgba, 'base64');
  writeFileSync(out, PNG.sync.write(png));
}
if (videoPath !== undefined && result.video) {
  writeFileSync(videoPath, Buffer.from(result.video.webm, 'base64'));
  console.log(`shot: wrote ${videoPath} (${result.video.frames} frames at ${request.video?.fps} fps: ${time} s)`);
}
if (exportPath !== undefined && result.exported !== undefined) {
  writeFileSync(exportPath, Buffer.from(result.exported, 'base64'));
  console.log(`shot: wrote ${exportPath} (the particles of the last step)`);
}
console.log(`shot: ${out !== undefined ? `wrote ${out} ` : ''}(${result.particles.toLocaleString('en')} particles, ${result.steps} steps, t = ${result.simTime.toFixed(4)} s, ${result.adapter})`);
