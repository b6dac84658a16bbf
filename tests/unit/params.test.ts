import { describe, expect, it } from 'vitest';
import { PARAMS, PARAM_KEYS, SCENE_IDS, describeRange, schemaDefaults } from '../../src/params/schema.ts';
import { formatNumber } from '../../src/params/format.ts';
import { checkValue, parseParams, toQueryString } from '../../src/params/validate.ts';
import { SCENES } from '../../src/scenes/catalog.ts';
import { validateParameters } from '../../src/physics/parameters.ts';
import { buildScene, sceneDefaults, sceneParameters, spacingFor } from '../../src/scenes/setup.ts';
import { latticeCount } from '../../src/physics/fill.ts';
import { idleValueNotes, paramApplies } from '../../src/params/applicability.ts';
import { SOLVER_CONTROLS, SOLVERS, solverOfControl } from '../../src/physics/solvers.ts';
import { DFSPH_DEFAULTS, dfsphSettingsOf } from '../../src/physics/dfsph.ts';
import { PBF_DEFAULTS, pbfSettingsOf } from '../../src/physics/pbf.ts';

describe('parameter schema', () => {
  it('each scene runs the solver the measurements chose (docs/solvers.md, Defaults): DFSPH, WCSPH in the still tank; the scenes with bodies DFSPH (the solver whose Archimedes test holds, docs/bodies.md)', () => {
    const solvers = Object.fromEntries(SCENE_IDS.map((id) => [id, sceneDefaults(id).solver]));
    expect(solvers).toEqual({ 'dam-break': 'dfsph', 'double-dam-break': 'dfsph', drop: 'dfsph', hydrostatic: 'wcsph', 'wave-tank': 'dfsph', obstacle: 'dfsph', floating: 'dfsph' });
  });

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

describe("the solvers' own controls (src/physics/solvers.ts)", () => {
  it('each is a schema parameter with its module\'s range and default, shown only with its solver', () => {
    const values = schemaDefaults();
    for (const solver of SOLVERS)
      for (const [key, control] of Object.entries(SOLVER_CONTROLS[solver])) {
        const spec = PARAMS[key as keyof typeof PARAMS];
        expect(spec, key).toMatchObject({ kind: 'number', min: control.min, max: control.max, default: control.default, label: control.label });
        expect(solverOfControl(key)).toBe(solver);
        for (const other of SOLVERS) expect(paramApplies(key as keyof typeof PARAMS, { ...values, solver: other }, SCENES['dam-break']), `${key} with ${other}`).toBe(other === solver);
      }
    expect(Object.keys(SOLVER_CONTROLS.wcsph)).toEqual([]);
  });

  it("the controls' defaults give each solver's default settings", () => {
    const values = schemaDefaults();
    const close = (a: Record<string, number>, b: Record<string, number>) => Object.keys(b).forEach((k) => expect(a[k], k).toBeCloseTo(b[k], 12));
    close({ ...dfsphSettingsOf(values) }, { ...DFSPH_DEFAULTS });
    close({ ...pbfSettingsOf(values) }, { ...PBF_DEFAULTS });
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
    expect(byKey.color).toMatch(/one of uniform, speed, acceleration, density/);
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

describe('values that do not act on the setup', () => {
  it('a value only another solver uses gets a note naming that solver; one that acts gets none', () => {
    const dfsph = sceneDefaults('dam-break');
    const notes = idleValueNotes(['eta', 'k', 'pbfiter', 'restitution', 'color', 'scene', 'solver'], dfsph, SCENES['dam-break']);
    expect(notes).toEqual([
      '"pbfiter" (PBF iterations) has no effect with solver=dfsph, this setup\'s solver; it acts with solver=pbf.',
      '"restitution" (wall restitution) has no effect with solver=dfsph, this setup\'s solver; it acts with solver=wcsph.',
    ]);
    // k stays DFSPH's artificial viscosity's c = √k while that is on; without it only WCSPH reads k.
    expect(idleValueNotes(['k'], { ...dfsph, av: 0 }, SCENES['dam-break'])).toEqual(['"k" (stiffness k) has no effect with solver=dfsph, this setup\'s solver; it acts with solver=wcsph.']);
    expect(idleValueNotes(['eta'], sceneDefaults('hydrostatic'), SCENES.hydrostatic)[0]).toContain('it acts with solver=dfsph');
  });

  it('a value the view or scene leaves idle gets a note too', () => {
    expect(idleValueNotes(['color'], { ...sceneDefaults('drop'), view: 'depth' }, SCENES.drop)).toEqual(['"color" (colour) has no effect in this scene and view; the panel hides it.']);
    expect(idleValueNotes(['interaction'], sceneDefaults('hydrostatic'), SCENES.hydrostatic)).toHaveLength(1);
  });
});

describe('scene lattices', () => {
  it("never fill more than the particles parameter's maximum: at the top of the range the lattice rounds down", () => {
    const max = PARAMS.particles.max;
    for (const id of SCENE_IDS) {
      const count = latticeCount(SCENES[id].fluid, spacingFor(SCENES[id], max));
      expect(count, id).toBeLessThanOrEqual(max);
      // The nearest lattice within the cap: no further than a few per cent below it.
      expect(count, id).toBeGreaterThan(0.9 * max);
    }
  });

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

describe('formatNumber', () => {
  it('prints whole numbers in full and others to three significant digits, without trailing zeros', () => {
    const cases: [number, string][] = [
      [1 / 30, '0.0333'], [2e-4, '0.0002'], [1e-6, '0.000001'], [1e-7, '1e-7'], [1.5e-7, '1.5e-7'],
      [9.81, '9.81'], [0.05, '0.05'], [0.02, '0.02'], [12.345, '12.3'], [1234.5, '1235'], [-1e6, '-1000000'],
      [16384, '16384'], [4_294_967_295, '4294967295'], [0.09999, '0.1'], [0, '0'],
    ];
    for (const [value, text] of cases) expect(formatNumber(value), String(value)).toBe(text);
  });

  it('is what the ranges in messages and the README table use', () => {
    expect(describeRange('dt')).toBe('0.000001 … 0.0333 s');
    const error = parseParams([['dt', '0.05']]).errors[0];
    expect(error.message).toBe('dt=0.05 is out of range; time step dt (dt) accepts 0.000001 … 0.0333 s.');
  });
});

describe('parameter-only changes', () => {
  it('sceneParameters gives the parameters buildScene does, for every scene and solver, without filling particles', () => {
    for (const id of SCENE_IDS)
      for (const solver of ['wcsph', 'dfsph'] as const) {
        const values = { ...sceneDefaults(id, solver), k: 150, viscosity: 0.3, gravity: 5 };
        expect(sceneParameters(id, values)).toEqual(buildScene(id, values).params);
      }
  });
});
