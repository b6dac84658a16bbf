/** A minimal reader of WGSL struct declarations (name: type fields), for layout tests. */
export interface WgslStructField {
  readonly name: string;
  readonly type: string;
}

export function parseWgslStruct(source: string, structName: string): WgslStructField[] {
  const withoutComments = source.replace(/\/\/[^\n]*/g, '');
  const match = new RegExp(`struct\\s+${structName}\\s*\\{([^}]*)\\}`).exec(withoutComments);
  if (!match) throw new Error(`struct ${structName} not found`);
  // Split on the commas between fields, not those inside array<T, N>.
  return match[1]
    .split(/,(?![^<]*>)/)
    .map((f) => f.trim())
    .filter((f) => f.length > 0)
    .map((f) => {
      const m = /^(?:@\w+(?:\([^)]*\))?\s+)*(\w+)\s*:\s*([\w<>, ]+)$/.exec(f);
      if (!m) throw new Error(`cannot read field "${f}" of ${structName}`);
      return { name: m[1], type: normaliseType(m[2]) };
    });
}

/**
 * vec3<f32> → vec3f, mat4x4<f32> → mat4x4f, atomic<u32> → u32 (the host sees its bits), so the
 * spellings compare equal to the host layout's.
 */
function normaliseType(type: string): string {
  const t = type.replace(/\s+/g, ' ').trim();
  const vec = /^vec([234])<(f32|u32|i32)>$/.exec(t);
  if (vec) return `vec${vec[1]}${vec[2][0]}`;
  if (t === 'atomic<u32>') return 'u32';
  return t === 'mat4x4<f32>' ? 'mat4x4f' : t;
}
