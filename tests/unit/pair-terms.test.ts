import { describe, expect, it } from 'vitest';
import { PAIR_TERMS, pairTermFlag, type PairTerm } from '../../src/physics/pair-terms/index.ts';
import { cohesionShape } from '../../src/physics/pair-terms/surface-tension.ts';
import { deriveConstants, type SphParameters } from '../../src/physics/parameters.ts';
import { SOLVERS } from '../../src/physics/solvers.ts';
import { fillBoxes } from '../../src/physics/fill.ts';
import { PARAMS } from '../../src/params/schema.ts';
import { paramApplies } from '../../src/params/applicability.ts';
import { SCENES } from '../../src/scenes/catalog.ts';
import { sceneDefaults, sceneParameters } from '../../src/scenes/setup.ts';
import { stepFeatures } from '../../src/sim/features.ts';
import { GPU_PAIR_TERMS, PAIR_TERM_PARAMS, packPairTermParams, pairTermsWgsl } from '../../src/sim/pair-terms.ts';
import { createState, referenceStep } from '../../src/reference/sph.ts';

describe('pair terms: one descriptor each, read by every layer', () => {
  it('each term has its control, its solvers, its flag and its uniforms, and the scene setup maps its control to its coefficient', () => {
    const defaults = sceneDefaults('dam-break');
    for (const term of PAIR_TERMS) {
      const spec = PARAMS[term.param.key];
      expect(spec.kind, term.id).toBe('number');
      expect(spec.default, term.id).toBe(term.param.default);
      for (const solver of SOLVERS) expect(paramApplies(term.param.key, { ...defaults, solver }, SCENES['dam-break']), `${term.id} with ${solver}`).toBe(term.solvers.includes(solver));
      const p = sceneParameters('dam-break', { ...defaults, [term.param.key]: 0.123 });
      expect(p[term.id], term.id).toBe(0.123);
      for (const name of Object.keys(term.uniforms)) expect(PAIR_TERM_PARAMS.fields.some((f) => f.name === name), `${term.id}: pairTerms.${name}`).toBe(true);
    }
  });

  it('a term is on where its solver adds it and its coefficient is not 0; off, its uniforms are 0', () => {
    for (const term of PAIR_TERMS)
      for (const solver of SOLVERS) {
        const on = sceneParameters('dam-break', { ...sceneDefaults('dam-break'), solver, [term.param.key]: 0.5 });
        const off = { ...on, [term.id]: 0 } as SphParameters;
        expect(stepFeatures(on, false).pairTerms[term.id], `${term.id} with ${solver}`).toBe(term.solvers.includes(solver));
        expect(stepFeatures(off, false).pairTerms[term.id]).toBe(false);
        const view = new DataView(packPairTermParams(off, deriveConstants(off)));
        for (const name of Object.keys(term.uniforms)) expect(view.getFloat32(PAIR_TERM_PARAMS.field(name).offset, true), `${term.id}.${name} off`).toBe(0);
      }
  });

  it('the joining WGSL is generated from the list: a term added to it gets its flag, uniform, sum, acceleration and inspector slot', () => {
    const extra: PairTerm = {
      id: 'exampleDrag', label: 'example drag', color: [1, 1, 0],
      param: { key: 'drag', unit: '1/s', default: 0, min: 0, max: 1, step: 0.1, label: 'drag', help: 'an example' },
      solvers: ['wcsph'],
      uniforms: { exampleDragRate: (rate) => rate },
      reference: () => ({ addPair: () => {}, scale: () => 1 }),
    };
    const code = pairTermsWgsl([...GPU_PAIR_TERMS, { term: extra, wgsl: '// the example term' }]);
    expect(pairTermFlag('exampleDrag')).toBe('EXAMPLE_DRAG');
    for (const expected of [
      'override EXAMPLE_DRAG: bool = false;',
      'exampleDragRate: f32,',
      'exampleDrag: vec3f,',
      'if (EXAMPLE_DRAG) { (*sums).exampleDrag += exampleDragPair(me, pair); }',
      'if (EXAMPLE_DRAG) { a.exampleDrag = exampleDragAcceleration(me, sums.exampleDrag); }',
      'if (EXAMPLE_DRAG) { total += a.exampleDrag; }',
      `const PAIR_TERM_COUNT: u32 = ${PAIR_TERMS.length + 1}u;`,
      '// the example term',
    ])
      expect(code).toContain(expected);
    expect(() => pairTermsWgsl([...GPU_PAIR_TERMS, { term: { ...extra, uniforms: { viscosity: (v) => v } }, wgsl: '' }])).toThrow(/uniform viscosity is another term's/);
  });
});

describe('surface tension (Akinci et al. 2013 cohesion)', () => {
  it("the cohesion kernel attracts beyond h/2, repels inside and vanishes at h (the paper's eq. 2)", () => {
    expect(cohesionShape(1)).toBeCloseTo(0, 15);
    expect(cohesionShape(0.75)).toBeGreaterThan(0);
    expect(cohesionShape(0.1)).toBeLessThan(0);
    // Continuous at q = 1/2: (1/2)⁶ = 2 (1/2)⁶ − 1/64.
    expect(cohesionShape(0.5)).toBeCloseTo(cohesionShape(0.5 + 1e-12), 9);
  });

  it('rounds a cube of fluid up in zero gravity, and without it the cube stays as it is; the centre of mass stays put', () => {
    // 8³ particles, s = 4 mm, k = 20 m²/s², in a tank far larger than the cube (no wall contact).
    const s = 0.004, side = 8 * s;
    const params: SphParameters = {
      smoothingRadius: 2 * s, particleSpacing: s, restDensity: 1000, stiffness: 20, restPressure: 0, clampNegativePressure: true,
      viscosity: 0.05, artificialViscosity: 0.02, gravity: [0, 0, 0], timeStep: 2e-4, wallRestitution: 0.3, wallModel: 'reflect',
      timeStepping: 'fixed', domain: { min: [0, 0, 0], max: [6 * side, 6 * side, 6 * side] },
    };
    const cube = [{ min: [2.5 * side, 2.5 * side, 2.5 * side] as [number, number, number], max: [3.5 * side, 3.5 * side, 3.5 * side] as [number, number, number] }];
    // How far from a sphere: the spread of the outer 30 % of radii about the centroid, over their mean.
    const roughness = (x: Float64Array) => {
      const n = x.length / 3;
      const centre = [0, 1, 2].map((a) => x.filter((_, k) => k % 3 === a).reduce((u, v) => u + v, 0) / n);
      const radii = Array.from({ length: n }, (_, i) => Math.hypot(...[0, 1, 2].map((a) => x[3 * i + a] - centre[a]))).sort((u, v) => u - v);
      const outer = radii.slice(Math.floor(0.7 * n));
      const mean = outer.reduce((u, v) => u + v, 0) / outer.length;
      return { centre, spread: Math.sqrt(outer.reduce((u, v) => u + (v - mean) ** 2, 0) / outer.length) / mean };
    };
    const run = (gamma: number) => {
      const p = { ...params, surfaceTension: gamma };
      const c = deriveConstants(p);
      const state = createState(fillBoxes(cube, s, 1, 0));
      for (let k = 0; k < 400; k++) referenceStep(state, p, c);
      return roughness(state.position);
    };
    const start = roughness(createState(fillBoxes(cube, s, 1, 0)).position);
    const still = run(0);
    const rounded = run(0.2);
    // Measured: 0.0840 at the start; 0.0840 after 0.08 s without surface tension (the corners feel a
    // little pressure: −1.3e-6), 0.0132 with γ = 0.2.
    expect(Math.abs(still.spread - start.spread)).toBeLessThan(1e-4);
    expect(rounded.spread).toBeLessThan(0.3 * start.spread);
    // The cohesion is equal and opposite pair by pair: no net force moves the blob.
    for (let a = 0; a < 3; a++) expect(Math.abs(rounded.centre[a] - start.centre[a])).toBeLessThan(1e-9);
  });
});
