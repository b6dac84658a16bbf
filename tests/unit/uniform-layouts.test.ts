import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { SIM_PARAMS, SIM_UNIFORM_STRUCTS } from '../../src/sim/uniforms.ts';
import { RENDER_UNIFORM_STRUCTS } from '../../src/render/uniforms.ts';
import { reflectStruct, structLayout, wgslStructFields } from '../../src/gpu/struct-layout.ts';

/** Size and alignment of each type, from the WGSL spec's table ("Alignment and Size"). */
const SPEC: Record<string, { align: number; size: number }> = {
  f32: { align: 4, size: 4 }, u32: { align: 4, size: 4 }, i32: { align: 4, size: 4 },
  vec2f: { align: 8, size: 8 }, vec2u: { align: 8, size: 8 }, vec2i: { align: 8, size: 8 },
  vec3f: { align: 16, size: 12 }, vec3u: { align: 16, size: 12 }, vec3i: { align: 16, size: 12 },
  vec4f: { align: 16, size: 16 }, vec4u: { align: 16, size: 16 }, vec4i: { align: 16, size: 16 },
  mat4x4f: { align: 16, size: 64 },
  'array<vec4f, 8>': { align: 16, size: 128 },
  'array<vec4f, 16>': { align: 16, size: 256 },
  'array<vec4f, 1024>': { align: 16, size: 16384 },
  'array<i32, 48>': { align: 4, size: 192 },
};

describe('host struct layouts, reflected from their WGSL declarations, follow the spec', () => {
  for (const entry of [...SIM_UNIFORM_STRUCTS, ...RENDER_UNIFORM_STRUCTS]) {
    const { layout, shader } = entry;
    it(`${layout.name} (${shader})`, () => {
      const source = 'source' in entry ? entry.source : readFileSync(new URL(`../../shaders/${shader}`, import.meta.url), 'utf8');
      const wgsl = wgslStructFields(source, layout.name);
      expect(layout.fields.map((f) => `${f.name}: ${f.type}`)).toEqual(wgsl.map((f) => `${f.name}: ${f.type}`));
      expect(wgsl.some((f) => f.name.startsWith('_pad')), 'padding is implicit').toBe(false);
      // Offsets and size from the spec's rules applied to the WGSL declaration.
      let offset = 0, align = 4;
      wgsl.forEach((field, i) => {
        const t = SPEC[field.type];
        offset = Math.ceil(offset / t.align) * t.align;
        expect(layout.fields[i].offset, `${layout.name}.${field.name}`).toBe(offset);
        offset += t.size;
        align = Math.max(align, t.align);
      });
      expect(layout.size).toBe(Math.ceil(offset / align) * align);
    });
  }

  it('SimParams packs scalars after vec3s into the same 16 bytes', () => {
    expect(SIM_PARAMS.field('cellSize').offset).toBe(12);
    expect(SIM_PARAMS.field('cellCount').offset).toBe(28);
    expect(SIM_PARAMS.field('invH').offset).toBe(80);
    expect(SIM_PARAMS.field('interactionPoint').offset).toBe(128);
    expect(SIM_PARAMS.size).toBe(192);
  });
});

describe('struct reflection', () => {
  const code = `
    // struct Commented { x: f32 }
    struct Sample {
      a: vec3<f32>,   // a comment, with a comma
      b: f32,
      c: array<vec4f, 4>,
      d: atomic<u32>,
      e: vec2i,
    }`;

  it('reads fields in order, spelling types as the host does, with the spec\'s offsets and implicit padding', () => {
    const layout = reflectStruct(code, 'Sample');
    expect(layout.fields.map((f) => [f.name, f.type, f.offset])).toEqual([
      ['a', 'vec3f', 0],
      ['b', 'f32', 12],
      ['c', 'array<vec4f, 4>', 16],
      ['d', 'u32', 80],
      ['e', 'vec2i', 88],
    ]);
    expect(layout.size).toBe(96);
  });

  it('names what is wrong: a missing struct, an unknown field, a field not given, a type or attribute the host cannot lay out', () => {
    expect(() => reflectStruct(code, 'Commented')).toThrow(/Commented is not declared/);
    const layout = reflectStruct(code, 'Sample');
    expect(() => layout.field('f')).toThrow(/Sample has no field f \(its fields: a, b, c, d, e\)/);
    const values = { a: [1, 2, 3], b: 4, c: new Float32Array(16), d: 5, e: [6, 7] };
    expect(() => layout.pack({ ...values, f: 1 })).toThrow(/Sample has no field f/);
    const { e: _, ...missing } = values;
    expect(() => layout.pack(missing)).toThrow(/Sample.e has no value/);
    expect(() => reflectStruct('struct Bad { m: mat3x3f }', 'Bad')).toThrow(/cannot lay out m: mat3x3f/);
    expect(() => reflectStruct('struct Moved { @align(16) x: f32 }', 'Moved')).toThrow(/does not lay out attributes/);
  });

  it('packs every field at its offset and leaves the padding zero', () => {
    const layout = structLayout('Two', [['v', 'vec3f'], ['n', 'u32'], ['w', 'vec2f']]);
    const view = new DataView(layout.pack({ v: [1, 2, 3], n: 7, w: [8, 9] }));
    expect([view.getFloat32(0, true), view.getFloat32(8, true), view.getUint32(12, true), view.getFloat32(20, true)]).toEqual([1, 3, 7, 9]);
    expect(layout.size).toBe(32);
    expect([view.getUint32(24, true), view.getUint32(28, true)]).toEqual([0, 0]);
  });
});
