/**
 * Host-side layout of a WGSL struct, reflected from the struct's one declaration — the WGSL's — so
 * that a field is added, moved or retyped in one place. `reflectStruct(code, name)` reads the
 * declaration from the shader source; tests check the offsets against the spec's table
 * (tests/unit/uniform-layouts.test.ts) and read every field back on the GPU
 * (tests/browser/uniform-layouts.test.ts).
 *
 * Offsets follow the WGSL alignment rules (WGSL spec, "Alignment and Size"): scalars align to 4,
 * vec2 to 8, vec3 and vec4 to 16 (a vec3 is 12 bytes, so a scalar may follow it in the same 16),
 * mat4x4f to 16 (64 bytes, column-major, as gl-matrix stores it), array<vec4f, N> to 16 (16N bytes),
 * array<i32, N> (or of atomic<i32>) to 4 (4N bytes);
 * the struct's size is rounded up to its largest alignment. The padding is implicit, as in WGSL:
 * no struct declares pad fields, and `pack` leaves the gaps zero.
 */
import { wgslCode } from './wgsl-bindings.ts';

export type WgslScalarType = 'f32' | 'u32' | 'i32';
export type WgslFieldType = WgslScalarType | `vec${2 | 3 | 4}${'f' | 'u' | 'i'}` | 'mat4x4f' | `array<vec4f, ${number}>` | `array<i32, ${number}>`;

export interface FieldLayout {
  readonly name: string;
  readonly type: WgslFieldType;
  readonly offset: number;
  readonly components: number;
  readonly scalar: WgslScalarType;
}

export interface StructLayout<Name extends string = string> {
  readonly name: string;
  readonly size: number;
  readonly fields: readonly FieldLayout[];
  /** The field called `name`; an error names the struct's fields when there is none. */
  field(name: Name): FieldLayout;
  /** Packs values into a new ArrayBuffer of `size` bytes. Every field must be given, and nothing else. */
  pack(values: Readonly<Record<Name, number | ArrayLike<number>>>): ArrayBuffer;
}

export function fieldShape(type: WgslFieldType): { components: number; scalar: WgslScalarType; align: number; size: number } {
  if (type === 'f32' || type === 'u32' || type === 'i32') return { components: 1, scalar: type, align: 4, size: 4 };
  if (type === 'mat4x4f') return { components: 16, scalar: 'f32', align: 16, size: 64 };
  const scalars = /^array<i32, (\d+)>$/.exec(type);
  if (scalars) {
    const n = Number(scalars[1]);
    return { components: n, scalar: 'i32', align: 4, size: 4 * n };
  }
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
  const byName = new Map(laidOut.map((f) => [f.name, f]));
  return {
    name,
    size,
    fields: laidOut,
    field(fieldName) {
      const found = byName.get(fieldName);
      if (!found) throw new Error(`${name} has no field ${fieldName} (its fields: ${laidOut.map((f) => f.name).join(', ')})`);
      return found;
    },
    pack(values) {
      for (const key of Object.keys(values)) if (!byName.has(key)) throw new Error(`${name} has no field ${key}`);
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

/** One field of a WGSL struct declaration, its type spelled as the host layout spells it. */
export interface WgslStructField {
  readonly name: string;
  readonly type: string;
}

/** The fields of `struct structName { … }` in a WGSL source, in order (comments ignored). */
export function wgslStructFields(code: string, structName: string): WgslStructField[] {
  const uncommented = wgslCode(code);
  const match = new RegExp(`\\bstruct\\s+${structName}\\s*\\{([^}]*)\\}`).exec(uncommented);
  if (!match) throw new Error(`struct ${structName} is not declared in the shader`);
  // Split on the commas between fields, not those inside array<T, N>.
  return match[1]
    .split(/,(?![^<]*>)/)
    .map((f) => f.trim())
    .filter((f) => f.length > 0)
    .map((f) => {
      // @align and @size would move the offsets the spec's rules give: the host does not lay them out.
      if (f.startsWith('@')) throw new Error(`struct ${structName}: the host does not lay out attributes ("${f}")`);
      const m = /^(\w+)\s*:\s*([\w<>, ]+)$/.exec(f);
      if (!m) throw new Error(`cannot read field "${f}" of struct ${structName}`);
      return { name: m[1], type: normaliseType(m[2]) };
    });
}

/**
 * vec3<f32> → vec3f, mat4x4<f32> → mat4x4f, atomic<u32> → u32 (the host sees its bits), so that
 * every spelling maps to one WgslFieldType.
 */
function normaliseType(type: string): string {
  const t = type.replace(/\s+/g, ' ').trim();
  const vec = /^vec([234])<(f32|u32|i32)>$/.exec(t);
  if (vec) return `vec${vec[1]}${vec[2][0]}`;
  if (t === 'atomic<u32>' || t === 'atomic<i32>') return t.slice(7, 10);
  const atomics = /^array<atomic<i32>, ?(\d+)>$/.exec(t);
  if (atomics) return `array<i32, ${atomics[1]}>`;
  return t === 'mat4x4<f32>' ? 'mat4x4f' : t;
}

const FIELD_TYPE = /^(f32|u32|i32|vec[234][fui]|mat4x4f|array<vec4f, \d+>|array<i32, \d+>)$/;

/** The host layout of `struct structName` as the WGSL source declares it. */
export function reflectStruct(code: string, structName: string): StructLayout {
  const fields = wgslStructFields(code, structName).map(({ name, type }) => {
    if (!FIELD_TYPE.test(type)) throw new Error(`struct ${structName}: the host cannot lay out ${name}: ${type}`);
    return [name, type as WgslFieldType] as const;
  });
  return structLayout(structName, fields);
}
