/** A minimal reader of WGSL struct declarations (name: type fields), for layout tests. */
export interface WgslStructField {
  readonly name: string;
  readonly type: string;
}

export function parseWgslStruct(source: string, structName: string): WgslStructField[] {
  const withoutComments = source.replace(/\/\/[^\n]*/g, '');
  const match = new RegExp(`struct\\s+${structName}\\s*\\{([^}]*)\\}`).exec(withoutComments);
  if (!match) throw new Error(`struct ${structName} not found`);
  return match[1]
    .split(',')
    .map((f) => f.trim())
    .filter((f) => f.length > 0)
    .map((f) => {
      const m = /^(?:@\w+(?:\([^)]*\))?\s+)*(\w+)\s*:\s*([\w<>]+)$/.exec(f);
      if (!m) throw new Error(`cannot read field "${f}" of ${structName}`);
      return { name: m[1], type: normaliseType(m[2]) };
    });
}

/** vec3<f32> → vec3f and mat4x4<f32> → mat4x4f, so both spellings compare equal. */
function normaliseType(type: string): string {
  const vec = /^vec([234])<(f32|u32|i32)>$/.exec(type);
  if (vec) return `vec${vec[1]}${vec[2][0]}`;
  return type === 'mat4x4<f32>' ? 'mat4x4f' : type;
}
