/**
 * Host-side layout of a WGSL struct in a uniform buffer, written once per struct and checked against
 * the WGSL declaration by tests (tests/unit/uniform-layouts.test.ts parses the shader's struct, and
 * tests/browser/uniform-layouts.test.ts reads every field back on the GPU).
 *
 * Offsets follow the WGSL alignment rules (WGSL spec, "Alignment and Size"): scalars align to 4,
 * vec2 to 8, vec3 and vec4 to 16 (a vec3 is 12 bytes, so a scalar may follow it in the same 16),
 * mat4x4f to 16 (64 bytes, column-major, as gl-matrix stores it), array<vec4f, N> to 16 (16N bytes);
 * the struct's size is rounded up to its largest alignment.
 */
export type WgslScalarType = 'f32' | 'u32' | 'i32';
export type WgslFieldType = WgslScalarType | `vec${2 | 3 | 4}${'f' | 'u' | 'i'}` | 'mat4x4f' | `array<vec4f, ${number}>`;

export interface FieldLayout {
  readonly name: string;
  readonly type: WgslFieldType;
  readonly offset: number;
  readonly components: number;
  readonly scalar: WgslScalarType;
}

export interface StructLayout<Name extends string> {
  readonly name: string;
  readonly size: number;
  readonly fields: readonly FieldLayout[];
  readonly byName: Readonly<Record<Name, FieldLayout>>;
  /** Packs values into a new ArrayBuffer of `size` bytes. Every field must be given. */
  pack(values: Readonly<Record<Name, number | ArrayLike<number>>>): ArrayBuffer;
}

export function fieldShape(type: WgslFieldType): { components: number; scalar: WgslScalarType; align: number; size: number } {
  if (type === 'f32' || type === 'u32' || type === 'i32') return { components: 1, scalar: type, align: 4, size: 4 };
  if (type === 'mat4x4f') return { components: 16, scalar: 'f32', align: 16, size: 64 };
  const array = /^array<vec4f, (\d+)>$/.exec(type);
  if (array) {
    const n = Number(array[1]);
    return { components: 4 * n, scalar: 'f32', align: 16, size: 16 * n };
  }
  const components = Number(type[3]);
  const suffix = type[4];
  const scalar: WgslScalarType = suffix === 'f' ? 'f32' : suffix === 'u' ? 'u32' : 'i32';
  const align = components === 2 ? 8 : 16;
  return { components, scalar, align, size: 4 * components };
}

const roundUp = (value: number, to: number) => Math.ceil(value / to) * to;

export function structLayout<const Name extends string>(
  name: string,
  fields: readonly (readonly [Name, WgslFieldType])[],
): StructLayout<Name> {
  let offset = 0;
  let maxAlign = 4;
  const laidOut: FieldLayout[] = [];
  for (const [fieldName, type] of fields) {
    const shape = fieldShape(type);
    offset = roundUp(offset, shape.align);
    laidOut.push({ name: fieldName, type, offset, components: shape.components, scalar: shape.scalar });
    offset += shape.size;
    maxAlign = Math.max(maxAlign, shape.align);
  }
  const size = roundUp(offset, maxAlign);
  const byName = Object.fromEntries(laidOut.map((f) => [f.name, f])) as Record<Name, FieldLayout>;
  return {
    name,
    size,
    fields: laidOut,
    byName,
    pack(values) {
      const buffer = new ArrayBuffer(size);
      const view = new DataView(buffer);
      for (const field of laidOut) {
        const value: number | ArrayLike<number> | undefined = values[field.name as Name];
        if (value === undefined) throw new Error(`${name}.${field.name} has no value`);
        const list: readonly number[] = typeof value === 'number' ? [value] : Array.from(value);
        if (list.length !== field.components)
          throw new Error(`${name}.${field.name} (${field.type}) needs ${field.components} values, got ${list.length}`);
        list.forEach((v, k) => {
          const at = field.offset + 4 * k;
          if (field.scalar === 'f32') view.setFloat32(at, v, true);
          else if (field.scalar === 'u32') {
            if (!Number.isInteger(v) || v < 0 || v > 0xffffffff) throw new RangeError(`${name}.${field.name} = ${v} is not a u32`);
            view.setUint32(at, v, true);
          } else view.setInt32(at, v, true);
        });
      }
      return buffer;
    },
  };
}
