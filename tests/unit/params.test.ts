import { describe, expect, it } from 'vitest';
import { PARAMS, PARAM_KEYS, schemaDefaults } from '../../src/params/schema.ts';
import { checkValue, parseParams, toQueryString } from '../../src/params/validate.ts';
import { SCENES } from '../../src/scenes/catalog.ts';
import { buildScene, sceneDefaults } from '../../src/scenes/setup.ts';
import { validateParameters } from '../../src/physics/parameters.ts';

describe('parameter schema', () => {
  it('every default is inside its own range and accepted by the validator', () => {
    const defaults = schemaDefaults();
    for (const key of PARAM_KEYS) {
      const checked = checkValue(key, defaults[key]);
      expect(checked.ok, key).toBe(true);
    }
  });

  it('every scene default is valid and every scene builds physical parameters that validate', () => {
    for (const scene of Object.values(SCENES)) {
      for (const [key, value] of Object.entries(scene.defaults)) expect(checkValue(key as keyof typeof PARAMS, value).ok, `${scene.id}.${key}`).toBe(true);
      const setup = buildScene(scene.id, { ...sceneDefaults(scene.id), particles: 2000 });
      expect(() => validateParameters(setup.params)).not.toThrow();
      const count = setup.positions.length / 3;
      // The lattice gives about the count asked for: whole layers, and where the fluid spans the tank
      // wall to wall, a whole number of them across it (n³-like steps: within 25 % at this small count).
      expect(Math.abs(count - 2000) / 2000, scene.id).toBeLessThan(0.25);
      for (let i = 0; i < setup.positions.length; i++) {
        const axis = i % 3;
        expect(setup.positions[i]).toBeGreaterThanOrEqual(scene.domain.min[axis]);
        expect(setup.positions[i]).toBeLessThanOrEqual(scene.domain.max[axis]);
      }
    }
  });
});

describe('URL parameters', () => {
  it('parses valid values and names the parameter and range of each bad one', () => {
    const { values, errors } = parseParams(
      new URLSearchParams('scene=drop&particles=32768&k=abc&viscosity=-1&dt=0.5&frobnicate=2&paused&color=plaid&iterations=2.5'),
    );
    expect(values).toEqual({ scene: 'drop', particles: 32768, paused: true });
    const byKey = Object.fromEntries(errors.map((e) => [e.key, e.message]));
    expect(byKey.k).toMatch(/k=abc is not a number; stiffness k \(k\) accepts 0.01 … 1000000 m²\/s²/);
    expect(byKey.viscosity).toMatch(/out of range.*0 … 1000 Pa·s/);
    expect(byKey.dt).toMatch(/out of range/);
    expect(byKey.frobnicate).toMatch(/unknown parameter "frobnicate"; known parameters: scene, particles/);
    expect(byKey.color).toMatch(/one of uniform, speed, density/);
    expect(byKey.iterations).toMatch(/not a whole number/);
    expect(errors).toHaveLength(6);
  });

  it('a link reproduces the setup: scene plus what differs from its defaults', () => {
    const defaults = sceneDefaults('wave-tank');
    const values = { ...defaults, k: 500, paused: true };
    const query = toQueryString(values, defaults);
    expect(query).toBe('scene=wave-tank&k=500&paused=1');
    const parsed = parseParams(new URLSearchParams(query));
    expect(parsed.errors).toEqual([]);
    expect({ ...defaults, ...parsed.values }).toEqual(values);
  });
});

describe('scene lattices', () => {
  it('fluid that spans the tank wall to wall has its first and last layers s/2 from both walls', () => {
    for (const id of ['hydrostatic', 'dam-break', 'wave-tank'] as const) {
      const setup = buildScene(id, { ...sceneDefaults(id), particles: 3000, gravity: 0, seed: 0 });
      const s = setup.params.particleSpacing;
      const zs = Array.from({ length: setup.positions.length / 3 }, (_, i) => setup.positions[3 * i + 2]);
      const d = SCENES[id].domain;
      // Jitter is ±5 % of s; the layers themselves sit at s/2 from z = min and z = max.
      expect(Math.min(...zs) - d.min[2], id).toBeGreaterThan(0.44 * s);
      expect(Math.min(...zs) - d.min[2], id).toBeLessThan(0.56 * s);
      expect(d.max[2] - Math.max(...zs), id).toBeGreaterThan(0.44 * s);
      expect(d.max[2] - Math.max(...zs), id).toBeLessThan(0.56 * s);
    }
  });
});
