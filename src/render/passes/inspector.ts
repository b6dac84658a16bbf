import { cachedBindGroupLayout, cachedPipelineLayout } from '../../gpu/pipeline-cache.ts';
import { createRenderPipeline } from '../../gpu/compute.ts';
import { renderShaderSource } from '../shaders.ts';
import { ALPHA_BLEND } from './environment.ts';
import { INSPECTOR_TERMS } from '../inspector-terms.ts';
import type { RenderFrame, RenderPass } from '../frame.ts';
import { bindGroupByName } from '../../gpu/wgsl-bindings.ts';

/** Segments of each of the support sphere's three great circles. */
const CIRCLE_SEGMENTS = 48;
/** Line-list vertices: three circles, two boxes of 12 edges, three segments per arrow. */
const LINE_VERTICES = 2 * (3 * CIRCLE_SEGMENTS + 24 + 3 * INSPECTOR_TERMS.length);

/** What the overlay reads: the simulation's inspection, its neighbours, the current positions. */
export interface InspectionSource {
  readonly inspection: GPUBuffer;
  readonly neighbours: GPUBuffer;
  /** Neighbours the inspection can hold (markers drawn: one more, the particle). */
  readonly capacity: number;
  readonly positions: GPUBuffer;
}

/**
 * The inspector's overlay over the finished image (shaders/inspector.wgsl): markers on the
 * inspected particle and its neighbours, its support sphere, voxel and searched voxels, and its
 * accelerations as arrows — all placed on the GPU from the inspection buffer, so the overlay is
 * never a frame behind the particles. Built the first time a particle is inspected.
 */
export class InspectorPass implements RenderPass {
  private group?: { key: readonly GPUBuffer[]; group: GPUBindGroup };

  private constructor(
    private readonly device: GPUDevice,
    private readonly dataLayout: GPUBindGroupLayout,
    private readonly markers: GPURenderPipeline,
    private readonly lines: GPURenderPipeline,
  ) {}

  static async create(device: GPUDevice, format: GPUTextureFormat, uniformLayout: GPUBindGroupLayout): Promise<InspectorPass> {
    const storage = (binding: number): GPUBindGroupLayoutEntry => ({ binding, visibility: GPUShaderStage.VERTEX, buffer: { type: 'read-only-storage' } });
    const dataLayout = cachedBindGroupLayout(device, { label: 'inspector', entries: [storage(0), storage(1), storage(2)] });
    const layout = cachedPipelineLayout(device, { label: 'inspector', bindGroupLayouts: [uniformLayout, dataLayout] });
    const code = renderShaderSource('inspector');
    const constants = { CIRCLE_SEGMENTS, ARROWS: INSPECTOR_TERMS.length, GRAVITY_ARROW: INSPECTOR_TERMS.findIndex((t) => t.key === 'gravity') };
    const target: GPUColorTargetState = { format, blend: ALPHA_BLEND };
    const [markers, lines] = await Promise.all([
      createRenderPipeline(device, 'inspector markers', code, (module) => ({
        layout,
        vertex: { module, entryPoint: 'vsMarker', constants },
        fragment: { module, entryPoint: 'fsMarker', targets: [target], constants },
        primitive: { topology: 'triangle-strip' },
      })),
      createRenderPipeline(device, 'inspector lines', code, (module) => ({
        layout,
        vertex: { module, entryPoint: 'vsLines', constants },
        fragment: { module, entryPoint: 'fsLines', targets: [target], constants },
        primitive: { topology: 'line-list' },
      })),
    ]);
    return new InspectorPass(device, dataLayout, markers, lines);
  }

  readonly label = 'inspector';

  /** Nothing while no particle is inspected. */
  encode({ encoder, output, uniformGroup: uniforms, inputs, profiler }: RenderFrame): void {
    const inspection = inputs.particles.inspection;
    if (!inspection) return;
    const source: InspectionSource = { inspection: inspection.buffer, neighbours: inspection.neighbours, capacity: inspection.capacity, positions: inputs.particles.positions };
    const pass = encoder.beginRenderPass({
      label: 'inspector',
      colorAttachments: [{ view: output, loadOp: 'load', storeOp: 'store' }],
      timestampWrites: profiler?.passTimestamps('inspector'),
    });
    pass.setBindGroup(0, uniforms);
    pass.setBindGroup(1, this.dataGroup(source));
    pass.setPipeline(this.markers);
    pass.draw(4, source.capacity + 1);
    pass.setPipeline(this.lines);
    pass.draw(LINE_VERTICES);
    pass.end();
  }

  /** The bind group, made again only when the simulation replaced one of its buffers. */
  private dataGroup(s: InspectionSource): GPUBindGroup {
    const key = [s.inspection, s.neighbours, s.positions] as const;
    if (!this.group || this.group.key.some((b, k) => b !== key[k])) {
      const group = bindGroupByName(this.device, { label: 'inspector', layout: this.dataLayout, code: renderShaderSource('inspector'), group: 1 }, {
        inspection: s.inspection,
        inspectedNeighbours: s.neighbours,
        positions: s.positions,
      });
      this.group = { key, group };
    }
    return this.group.group;
  }
}
