/**
 * npm run posters [-- --only dam-break,drop] [--width 960 --height 540] [--gpu]
 *
 * A poster per scene in public/posters/<scene>.jpg (Vite ships public/ with the static files): a
 * still of the scene at its defaults at a moment that shows what it is about, rendered headless by
 * npm run shot. Where WebGPU is missing, embed.html shows the scene's poster and <sph-fluid
 * poster="…"> the one it names (src/app/poster.ts). Each scene is one shot, so each shows its own
 * progress and none meets a protocol timeout.
 */
import { spawnSync } from 'node:child_process';
import { mkdirSync, statSync } from 'node:fs';
import { SCENE_IDS, type SceneId } from '../src/params/schema.ts';
import { parseArgs } from '../bench/lib/headless.ts';

/** The simulated time each poster shows [s]: the front mid-tank, the splash, the wave, the strike, the bodies afloat. */
const POSTER_TIME: Record<SceneId, number> = {
  'dam-break': 0.12,
  'double-dam-break': 0.12,
  drop: 0.2,
  hydrostatic: 0.01,
  'wave-tank': 0.6,
  obstacle: 0.25,
  floating: 0.6,
};

export const POSTER_DIR = 'public/posters';

const args = parseArgs(process.argv.slice(2));
const only = args.has('only') ? String(args.get('only')).split(',') : [...SCENE_IDS];
const unknown = only.filter((s) => !(SCENE_IDS as readonly string[]).includes(s));
if (unknown.length > 0) {
  console.error(`posters: no scene ${unknown.join(', ')}; the scenes are ${SCENE_IDS.join(', ')}`);
  process.exit(2);
}
mkdirSync(POSTER_DIR, { recursive: true });
const size = ['--width', String(args.get('width') ?? 960), '--height', String(args.get('height') ?? 540)];
for (const [k, scene] of only.entries()) {
  const out = `${POSTER_DIR}/${scene}.jpg`;
  console.log(`posters: ${k + 1}/${only.length} ${scene} at t = ${POSTER_TIME[scene as SceneId]} s → ${out}`);
  const shot = spawnSync('npx', ['tsx', 'scripts/shot.ts', '--scene', scene, '--time', String(POSTER_TIME[scene as SceneId]), '--out', out, ...size, ...(args.has('gpu') ? ['--gpu'] : [])], { stdio: 'inherit' });
  if (shot.status !== 0) {
    console.error(`posters: the shot of ${scene} failed (exit ${shot.status}); the posters before it are written`);
    process.exit(1);
  }
  console.log(`posters: wrote ${out} (${Math.round(statSync(out).size / 1024)} KiB)`);
}
