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
      // The lattice gives about the count asked for (whole layers: within 10 % at this small count).
      expect(Math.abs(count - 2000) / 2000, scene.id).toBeLessThan(0.1);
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
