/**
 * The G-buffer at render resolution: linear view depth (raw, and two ping-pong targets for the
 * curvature flow), particle colour, hardware depth for the sphere pass, and thickness at half
 * resolution (it is smooth, and the additive pass is fill-rate bound).
 */
export class GBuffer {
  readonly rawDepth: GPUTexture;
  readonly flowA: GPUTexture;
  readonly flowB: GPUTexture;
  readonly color: GPUTexture;
  readonly hardwareDepth: GPUTexture;
  readonly thickness: GPUTexture;

  static readonly DEPTH_FORMAT: GPUTextureFormat = 'r32float';
  static readonly COLOR_FORMAT: GPUTextureFormat = 'rgba8unorm';
  static readonly HARDWARE_DEPTH_FORMAT: GPUTextureFormat = 'depth32float';
  static readonly THICKNESS_FORMAT: GPUTextureFormat = 'r16float';

  constructor(
    device: GPUDevice,
    readonly width: number,
    readonly height: number,
  ) {
    const size = { width, height };
    const T = GPUTextureUsage;
    this.rawDepth = device.createTexture({
      label: 'raw depth',
      size,
      format: GBuffer.DEPTH_FORMAT,
      usage: T.RENDER_ATTACHMENT | T.TEXTURE_BINDING | T.COPY_SRC,
    });
    this.flowA = device.createTexture({ label: 'flow depth A', size, format: GBuffer.DEPTH_FORMAT, usage: T.STORAGE_BINDING | T.TEXTURE_BINDING | T.COPY_SRC });
    this.flowB = device.createTexture({ label: 'flow depth B', size, format: GBuffer.DEPTH_FORMAT, usage: T.STORAGE_BINDING | T.TEXTURE_BINDING | T.COPY_SRC });
    this.color = device.createTexture({ label: 'particle colour', size, format: GBuffer.COLOR_FORMAT, usage: T.RENDER_ATTACHMENT | T.TEXTURE_BINDING });
    this.hardwareDepth = device.createTexture({ label: 'sphere depth', size, format: GBuffer.HARDWARE_DEPTH_FORMAT, usage: T.RENDER_ATTACHMENT });
    this.thickness = device.createTexture({
      label: 'thickness',
      size: { width: Math.max(1, Math.ceil(width / 2)), height: Math.max(1, Math.ceil(height / 2)) },
      format: GBuffer.THICKNESS_FORMAT,
      usage: T.RENDER_ATTACHMENT | T.TEXTURE_BINDING,
    });
  }

  destroy(): void {
    for (const t of [this.rawDepth, this.flowA, this.flowB, this.color, this.hardwareDepth, this.thickness]) t.destroy();
  }
}
