/**
 * The buffer bindings a WGSL source declares, read from the source itself, so that a pass's bind
 * group layout and the names its buffers are bound by are written once: in the shader.
 * Each declaration is `@group(g) @binding(b) var<address space[, access]> name: type;`
 * (uniform, storage with read or read_write access; storage without an access mode is read).
 */
export interface WgslBinding {
  readonly group: number;
  readonly binding: number;
  readonly name: string;
  readonly kind: 'uniform' | 'read-only-storage' | 'storage';
}

const DECLARATION = /@group\((\d+)\)\s*@binding\((\d+)\)\s*var<\s*(uniform|storage)\s*(?:,\s*(read|read_write)\s*)?>\s*(\w+)\s*:/g;

/** Group `group`'s buffer bindings in binding order; they must be numbered 0, 1, 2, … without gaps. */
export function reflectBindings(code: string, group: number, source = 'shader'): WgslBinding[] {
  // Comments may quote declarations; only code counts.
  const uncommented = code.replace(/\/\/[^\n]*/g, '').replace(/\/\*[\s\S]*?\*\//g, '');
  const found: WgslBinding[] = [];
  for (const m of uncommented.matchAll(DECLARATION)) {
    if (Number(m[1]) !== group) continue;
    const kind = m[3] === 'uniform' ? 'uniform' : m[4] === 'read_write' ? 'storage' : 'read-only-storage';
    found.push({ group, binding: Number(m[2]), name: m[5], kind });
  }
  found.sort((a, b) => a.binding - b.binding);
  found.forEach((b, i) => {
    if (b.binding !== i) throw new Error(`${source}: group ${group} binding ${i} is ${b.binding === found[i - 1]?.binding ? 'declared twice' : 'missing'} (bindings must be 0, 1, 2, … without gaps)`);
  });
  return found;
}
