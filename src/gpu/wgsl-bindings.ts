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

/** WGSL without its comments: a comment may quote a declaration, and only code counts. */
export function wgslCode(code: string): string {
  return code.replace(/\/\/[^\n]*/g, '').replace(/\/\*[\s\S]*?\*\//g, '');
}

const DECLARATION = /@group\((\d+)\)\s*@binding\((\d+)\)\s*var<\s*(uniform|storage)\s*(?:,\s*(read|read_write)\s*)?>\s*(\w+)\s*:/g;

/** Group `group`'s buffer bindings in binding order; they must be numbered 0, 1, 2, … without gaps. */
export function reflectBindings(code: string, group: number, source = 'shader'): WgslBinding[] {
  const uncommented = wgslCode(code);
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

/** What a WGSL binding can be bound to: a buffer (whole), a texture (its default view), a view or a sampler. */
export type NamedResource = GPUBuffer | GPUTexture | GPUTextureView | GPUSampler;

const RESOURCE_DECLARATION = /@group\((\d+)\)\s*@binding\((\d+)\)\s*var(?:<[^>]*>)?\s+(\w+)\s*:/g;

/** Every resource group `group` of a WGSL source declares — buffers, textures and samplers — in binding order. */
export function reflectResources(code: string, group: number): { readonly binding: number; readonly name: string }[] {
  const uncommented = wgslCode(code);
  const found: { binding: number; name: string }[] = [];
  for (const m of uncommented.matchAll(RESOURCE_DECLARATION)) if (Number(m[1]) === group) found.push({ binding: Number(m[2]), name: m[3] });
  return found.sort((a, b) => a.binding - b.binding);
}

function bindingResource(resource: NamedResource): GPUBindingResource {
  if ('mapAsync' in resource) return { buffer: resource };
  if ('createView' in resource) return resource.createView();
  return resource;
}

/**
 * A bind group whose entries are given by the names the WGSL declares (`resources.rawDepth` binds
 * `var rawDepth: texture_2d<f32>` at whatever binding it is declared): two resources of the same
 * type cannot be swapped by their order. A declared name with no resource, or a resource the
 * shader does not declare, is an error naming the shader's bindings.
 */
export function bindGroupByName(
  device: GPUDevice,
  descriptor: { readonly label: string; readonly layout: GPUBindGroupLayout; readonly code: string; readonly group?: number },
  resources: Readonly<Record<string, NamedResource>>,
): GPUBindGroup {
  const declared = reflectResources(descriptor.code, descriptor.group ?? 0);
  const names = declared.map((d) => d.name);
  const missing = names.filter((name) => !(name in resources));
  const unknown = Object.keys(resources).filter((name) => !names.includes(name));
  if (missing.length > 0 || unknown.length > 0)
    throw new Error(
      `${descriptor.label}: ${[missing.length ? `nothing bound to ${missing.join(', ')}` : '', unknown.length ? `no binding named ${unknown.join(', ')}` : ''].filter(Boolean).join('; ')} ` +
        `(group ${descriptor.group ?? 0} declares ${names.join(', ')})`,
    );
  return device.createBindGroup({
    label: descriptor.label,
    layout: descriptor.layout,
    entries: declared.map(({ binding, name }) => ({ binding, resource: bindingResource(resources[name]) })),
  });
}
