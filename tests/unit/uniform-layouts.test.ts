import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { SIM_PARAMS, SIM_UNIFORM_STRUCTS } from '../../src/sim/uniforms.ts';
import { RENDER_UNIFORM_STRUCTS } from '../../src/render/uniforms.ts';
import { parseWgslStruct } from '../support/wgsl-struct.ts';

/** Size and alignment of each type, from the WGSL spec's table ("Alignment and Size"). */
const SPEC: Record<string, { align: number; size: number }> = {
  f32: { align: 4, size: 4 }, u32: { align: 4, size: 4 }, i32: { align: 4, size: 4 },
  vec2f: { align: 8, size: 8 }, vec2u: { align: 8, size: 8 }, vec2i: { align: 8, size: 8 },
  vec3f: { align: 16, size: 12 }, vec3u: { align: 16, size: 12 }, vec3i: { align: 16, size: 12 },
  vec4f: { align: 16, size: 16 }, vec4u: { align: 16, size: 16 }, vec4i: { align: 16, size: 16 },
  mat4x4f: { align: 16, size: 64 },
  'array<vec4f, 16>': { align: 16, size: 256 },
  'array<vec4f, 1024>': { align: 16, size: 16384 },
};

describe('uniform struct layouts match their WGSL declarations', () => {
  for (const { layout, shader } of [...SIM_UNIFORM_STRUCTS, ...RENDER_UNIFORM_STRUCTS]) {
    it(`${layout.name} (${shader})`, () => {
      const source = readFileSync(new URL(`../../shaders/${shader}`, import.meta.url), 'utf8');
      const wgsl = parseWgslStruct(source, layout.name);
      expect(layout.fields.map((f) => `${f.name}: ${f.type}`)).toEqual(wgsl.map((f) => `${f.name}: ${f.type}`));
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
      expect(layout.size % 16).toBe(0); // uniform buffer structs: a multiple of 16
    });
  }

  it('SimParams packs scalars after vec3s into the same 16 bytes', () => {
    expect(SIM_PARAMS.byName.cellSize.offset).toBe(12);
    expect(SIM_PARAMS.byName.cellCount.offset).toBe(28);
    expect(SIM_PARAMS.byName.invH.offset).toBe(80);
    expect(SIM_PARAMS.byName.interactionPoint.offset).toBe(128);
    expect(SIM_PARAMS.size).toBe(192);
  });
});
