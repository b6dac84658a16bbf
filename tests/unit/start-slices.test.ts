import { describe, expect, it } from 'vitest';
import { fillShapes, fillSlices, latticeCount, type FluidShape, type HydrostaticStart } from '../../src/physics/fill.ts';
import { runNow, runSliced } from '../../src/physics/sliced.ts';
import { IDENTITY, conjugate, outsideBodies, rotate, signedDistance } from '../../src/physics/bodies.ts';
import { SCENE_IDS } from '../../src/params/schema.ts';
import { SCENES } from '../../src/scenes/catalog.ts';
import { buildScene, buildSceneSliced, sceneDefaults } from '../../src/scenes/setup.ts';

/** FNV-1a of the bytes: a fill pinned to the bit. */
function fnv1a(values: Float32Array): string {
  const bytes = new Uint8Array(values.buffer, values.byteOffset, values.byteLength);
  let h = 0x811c9dc5;
  for (const b of bytes) h = Math.imul(h ^ b, 0x01000193) >>> 0;
  return h.toString(16).padStart(8, '0');
}

/** The count by its definition: every lattice point of the bounding box tested. */
function bruteBallCount(ball: { center: [number, number, number]; radius: number }, spacing: number): number {
  const { center: c, radius: r } = ball;
  const min = c.map((x) => x - r);
  const n = Math.max(0, Math.floor((2 * r) / spacing + 1e-6));
  let count = 0;
  for (let k = 0; k < n; k++)
    for (let j = 0; j < n; j++)
      for (let i = 0; i < n; i++)
        if (Math.hypot(min[0] + (i + 0.5) * spacing - c[0], min[1] + (j + 0.5) * spacing - c[1], min[2] + (k + 0.5) * spacing - c[2]) <= r) count++;
  return count;
}

/** Whether two fills are the same to the bit. */
function sameBits(a: Float32Array, b: Float32Array): boolean {
  return Buffer.from(a.buffer, a.byteOffset, a.byteLength).equals(Buffer.from(b.buffer, b.byteOffset, b.byteLength));
}

const HYDROSTATIC: HydrostaticStart = { gravity: 9.81, soundSpeed2: 100 };

describe('the lattice fill', () => {
  it('gives the very positions it gave before it was sliced (pinned by hash, box and ball, with and without the hydrostatic start)', () => {
    const cases: [readonly FluidShape[], number, number, HydrostaticStart | undefined, number, string][] = [
      [SCENES['dam-break'].fluid, 0.004, 1, undefined, 2744, 'b03f065c'],
      [SCENES.hydrostatic.fluid, 0.004, 2, HYDROSTATIC, 2744, '27d50c20'],
      [SCENES.drop.fluid, 0.006, 3, undefined, 4517, '16b52815'],
      [SCENES['double-dam-break'].fluid, 0.005, 4, { gravity: 9.81, soundSpeed2: 50 }, 5324, '2a42b243'],
    ];
    for (const [shapes, spacing, seed, hydrostatic, count, hash] of cases) {
      const positions = fillShapes(shapes, spacing, seed, 0.05, hydrostatic);
      expect(positions.length / 3).toBe(count);
      expect(fnv1a(positions)).toBe(hash);
    }
  });

  it('sliced, pausing after every row, equals the fill run at once, for every scene at several counts', async () => {
    for (const id of SCENE_IDS)
      for (const particles of [500, 6000, 40_000]) {
        const values = { ...sceneDefaults(id), particles };
        const now = buildScene(id, values);
        const fractions: number[] = [];
        const sliced = await buildSceneSliced(id, values);
        expect(sliced.params).toEqual(now.params);
        expect(sameBits(sliced.positions, now.positions), `${id} at ${particles}`).toBe(true);
        // The same job with a slice of 0 ms pauses at every row.
        const shapes = SCENES[id].fluid;
        const paused = await runSliced(fillSlices(shapes, now.params.particleSpacing, values.seed, 0.05, HYDROSTATIC), (f) => fractions.push(f), 0);
        expect(sameBits(paused, fillShapes(shapes, now.params.particleSpacing, values.seed, 0.05, HYDROSTATIC)), `${id} at ${particles}, paused`).toBe(true);
        expect(fractions.length).toBeGreaterThan(1);
        expect(fractions.every((f, i) => i === 0 || f >= fractions[i - 1])).toBe(true);
        expect(fractions.at(-1)).toBe(1);
      }
  });

  it('leaves out the fluid in and near each body as a particle-by-particle filter does (the carve-out, sliced)', () => {
    for (const id of ['obstacle', 'floating'] as const) {
      const values = { ...sceneDefaults(id), particles: 40_000 };
      const { params } = buildScene(id, values);
      const filled = fillShapes(SCENES[id].fluid, params.particleSpacing, values.seed, 0.05);
      const margin = params.particleSpacing / 2;
      // The scenes' bodies start clear of the fluid (the box beside the column, the others above the
      // pool): moved down into it, tilted, so that the carve-out has something to carve.
      const tilt = [Math.sin(0.2), 0, 0, Math.cos(0.2)] as const;
      const bodies = params.bodies!.map((b) => ({ ...b, position: [b.position[0] * 0.5, 0.03, b.position[2]] as const, orientation: tilt }));
      const kept: number[] = [];
      for (let i = 0; i < filled.length; i += 3) {
        const p = [filled[i], filled[i + 1], filled[i + 2]] as const;
        const inside = bodies.some((b) => signedDistance(b.shape, rotate(conjugate(b.orientation ?? IDENTITY), [p[0] - b.position[0], p[1] - b.position[1], p[2] - b.position[2]])) < margin);
        if (!inside) kept.push(...p);
      }
      const carved = outsideBodies(filled, bodies, margin);
      expect(kept.length).toBeLessThan(filled.length);
      expect(sameBits(carved, Float32Array.from(kept)), id).toBe(true);
    }
  });

  it('a job that fits one slice reports no progress', async () => {
    const fractions: number[] = [];
    const positions = await runSliced(fillSlices(SCENES['dam-break'].fluid, 0.01, 1), (f) => fractions.push(f), 60_000);
    expect(sameBits(positions, runNow(fillSlices(SCENES['dam-break'].fluid, 0.01, 1)))).toBe(true);
    expect(fractions).toEqual([]);
  });

  it("counts a ball's lattice points as testing each of them does, and as many as the fill makes", () => {
    let seed = 1;
    const random = () => (seed = (seed * 16807) % 2147483647) / 2147483647;
    for (let t = 0; t < 200; t++) {
      const ball = { center: [random(), random(), random()] as [number, number, number], radius: 0.01 + 0.3 * random() };
      const spacing = ball.radius / (1 + 30 * random());
      expect(latticeCount([{ kind: 'ball', ...ball }], spacing)).toBe(bruteBallCount(ball, spacing));
    }
    // Lattice points exactly on the sphere: a radius a whole number of spacings, centres on the lattice's planes.
    for (const radius of [0.25, 1, 0.3])
      for (const n of [1, 2, 3, 5, 8, 13, 20, 32])
        for (const spacing of [radius / n, (2 * radius) / n, radius / (n + 0.5)]) {
          const ball = { center: [0.5, 0.5, 0] as [number, number, number], radius };
          expect(latticeCount([{ kind: 'ball', ...ball }], spacing)).toBe(bruteBallCount(ball, spacing));
        }
    const drop = SCENES.drop.fluid;
    expect(fillShapes(drop, 0.004, 1).length / 3).toBe(latticeCount(drop, 0.004));
  });
});

describe('the particle upload', () => {
  it('writes, slice by slice, the vec4 positions and velocities, the ids and ρ0 of one whole write', async () => {
    // Only the usage flags of the buffers it creates are read outside a device.
    Object.assign(globalThis, { GPUBufferUsage: { STORAGE: 0x80, COPY_SRC: 0x4, COPY_DST: 0x8, VERTEX: 0x20, UNIFORM: 0x40 } });
    const { ParticleBuffers } = await import('../../src/sim/resources.ts');
    const registry = { create: (d: GPUBufferDescriptor) => ({ label: d.label, size: d.size }), destroy: () => undefined };
    const n = 3 * 65_536 + 17; // slices of 65,536 and a short last one
    const particles = new ParticleBuffers(registry as never, n, 8);
    const written = new Map<unknown, Uint8Array>();
    const cleared: unknown[] = [];
    let waits = 0;
    const queue = {
      writeBuffer(buffer: { size: number }, offset: number, data: Float32Array | Uint32Array, dataOffset = 0, size = data.length - dataOffset) {
        const target = written.get(buffer) ?? new Uint8Array(buffer.size);
        written.set(buffer, target);
        target.set(new Uint8Array(data.buffer, data.byteOffset + dataOffset * data.BYTES_PER_ELEMENT, size * data.BYTES_PER_ELEMENT), offset);
      },
      submit: () => undefined,
      onSubmittedWorkDone: () => Promise.resolve(waits++),
    };
    const device = { queue, createCommandEncoder: () => ({ clearBuffer: (b: unknown) => cleared.push(b), finish: () => ({}) }) };
    const positions = new Float32Array(3 * n).map((_, i) => Math.sin(i));
    const velocities = new Float32Array(3 * n).map((_, i) => Math.cos(i));
    const fractions: number[] = [];
    await runSliced(particles.upload(device as never, positions, velocities, 998.5), (f) => fractions.push(f), 0);
    expect(fractions).toEqual([0, 1, 2, 3].map((k) => (65_536 * k) / n).concat(1));
    // Each slice waits for the GPU process to have taken in the one before.
    expect(waits).toBe(4);
    const vec4 = (xyz: Float32Array) => new Float32Array(4 * n).map((_, i) => (i % 4 === 3 ? 0 : xyz[3 * Math.floor(i / 4) + (i % 4)]));
    const same = (buffer: GPUBuffer, expected: Float32Array | Uint32Array) => Buffer.from(written.get(buffer)!).equals(Buffer.from(expected.buffer));
    expect(same(particles.current.positions, vec4(positions))).toBe(true);
    expect(same(particles.current.velocities, vec4(velocities))).toBe(true);
    expect(same(particles.current.ids, new Uint32Array(n).map((_, i) => i))).toBe(true);
    expect(same(particles.density, new Float32Array(n).fill(998.5))).toBe(true);
    // Without velocities, the GPU clears them: nothing is written.
    written.clear();
    runNow(particles.upload(device as never, positions, undefined, 998.5));
    expect(cleared).toEqual([particles.current.velocities]);
    expect(written.has(particles.current.velocities)).toBe(false);
    expect(same(particles.current.positions, vec4(positions))).toBe(true);
  });
});
