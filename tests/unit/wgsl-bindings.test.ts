import { describe, expect, it } from 'vitest';
import { bindGroupByName, reflectBindings, reflectResources } from '../../src/gpu/wgsl-bindings.ts';
import { RENDER_SHADER_NAMES, renderShaderSource } from '../../src/render/shaders.ts';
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

describe('render bind groups bound by the names their WGSL declares', () => {
  const code = `
    @group(0) @binding(0) var<uniform> render: R;
    @group(0) @binding(2) var linearSampler: sampler;
    @group(0) @binding(1) var depthIn: texture_2d<f32>;
    @group(0) @binding(3) var depthOut: texture_storage_2d<r32float, write>;
    @group(1) @binding(0) var<storage, read> lists: array<u32>;`;
  // A stand-in device that returns the descriptor it was given; a stand-in buffer, texture and sampler.
  const device = { createBindGroup: (d: GPUBindGroupDescriptor) => d } as unknown as GPUDevice;
  const layout = {} as GPUBindGroupLayout;
  const buffer = { mapAsync: () => undefined } as unknown as GPUBuffer;
  const view = { label: 'view' } as GPUTextureView;
  const texture = { createView: () => view } as unknown as GPUTexture;
  const sampler = { label: 'sampler' } as GPUSampler;

  it('reads buffers, textures, storage textures and samplers, per group, in binding order', () => {
    expect(reflectResources(code, 0)).toEqual([
      { binding: 0, name: 'render' },
      { binding: 1, name: 'depthIn' },
      { binding: 2, name: 'linearSampler' },
      { binding: 3, name: 'depthOut' },
    ]);
    expect(reflectResources(code, 1)).toEqual([{ binding: 0, name: 'lists' }]);
  });

  it('puts each resource at its declared binding: a buffer whole, a texture by its view', () => {
    const d = bindGroupByName(device, { label: 'filter', layout, code }, { depthOut: texture, linearSampler: sampler, render: buffer, depthIn: view }) as unknown as GPUBindGroupDescriptor;
    expect([...d.entries].map((e) => e.binding)).toEqual([0, 1, 2, 3]);
    expect([...d.entries].map((e) => e.resource)).toEqual([{ buffer }, view, sampler, view]);
  });

  it('refuses a declared binding left unbound and a name the shader does not declare', () => {
    expect(() => bindGroupByName(device, { label: 'filter', layout, code }, { render: buffer, depthIn: view, linearSampler: sampler })).toThrow(/filter: nothing bound to depthOut \(group 0 declares render, depthIn, linearSampler, depthOut\)/);
    expect(() => bindGroupByName(device, { label: 'lists', layout, code, group: 1 }, { lists: buffer, list: buffer })).toThrow(/no binding named list/);
  });

  it('every render pass declares distinct names in each group', () => {
    for (const name of RENDER_SHADER_NAMES)
      for (const group of [0, 1]) {
        const names = reflectResources(renderShaderSource(name), group).map((r) => r.name);
        expect(new Set(names).size, `${name} group ${group}`).toBe(names.length);
      }
  });
});
