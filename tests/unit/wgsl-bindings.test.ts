import { describe, expect, it } from 'vitest';
import { reflectBindings } from '../../src/gpu/wgsl-bindings.ts';
import { SIM_SHADER_NAMES, simShaderSource } from '../../src/sim/shaders.ts';

describe('bindings reflected from WGSL (the one declaration of each pass\'s bind group)', () => {
  it('reads each declaration\'s slot, name and buffer kind, in binding order, and skips comments', () => {
    const code = `
      // @group(0) @binding(0) var<uniform> quoted: T;  (a comment, not a binding)
      @group(0) @binding(2) var<storage, read_write> out: array<f32>;
      @group(0) @binding(0) var<uniform> params: P;
      @group(1) @binding(0) var<uniform> walls: W;
      @group(0) @binding(1) var<storage, read> inputs: array<vec4f>;
      @group(0) @binding(3) var<storage> plain: array<u32>;`;
    expect(reflectBindings(code, 0)).toEqual([
      { group: 0, binding: 0, name: 'params', kind: 'uniform' },
      { group: 0, binding: 1, name: 'inputs', kind: 'read-only-storage' },
      { group: 0, binding: 2, name: 'out', kind: 'storage' },
      { group: 0, binding: 3, name: 'plain', kind: 'read-only-storage' },
    ]);
    expect(reflectBindings(code, 1).map((b) => b.name)).toEqual(['walls']);
  });

  it('refuses a gap or a slot declared twice, naming the source', () => {
    expect(() => reflectBindings('@group(0) @binding(1) var<uniform> p: P;', 0, 'gap.wgsl')).toThrow(/gap\.wgsl: group 0 binding 0 is missing/);
    expect(() => reflectBindings('@group(0) @binding(0) var<uniform> p: P;\n@group(0) @binding(0) var<uniform> q: P;', 0, 'twice.wgsl')).toThrow(/binding 1 is declared twice/);
  });

  it('every simulation pass, as compiled (with and without the ghost walls), declares group 0 without gaps and with distinct names', () => {
    for (const name of SIM_SHADER_NAMES)
      for (const ghostWalls of [false, true]) {
        const bindings = reflectBindings(simShaderSource(name, { ghostWalls }), 0, name);
        expect(bindings.length, name).toBeGreaterThan(1);
        expect(new Set(bindings.map((b) => b.name)).size, name).toBe(bindings.length);
      }
  });
});
