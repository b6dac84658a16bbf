import type { BufferRegistry } from '../../gpu/buffer-registry.ts';
import type { DerivedConstants, SphParameters } from '../../physics/parameters.ts';
import type { StepFeatures } from '../features.ts';
import type { SimStage } from '../stage.ts';
import { RigidBodies, type BodyResources } from './bodies.ts';
import { TankWalls } from './tank-walls.ts';

/**
 * The step's boundary sources: the tank's walls always, the bodies in the water only in a scene
 * that has them (pruning). The simulation writes them with the parameters, binds what they give
 * and appends the bodies' passes to the solver's.
 */
export class Boundaries {
  readonly walls: TankWalls;
  private rigid?: RigidBodies;

  constructor(
    private readonly device: GPUDevice,
    private readonly registry: BufferRegistry,
    private readonly cellsPerH: number,
  ) {
    this.walls = new TankWalls(device, registry);
  }

  /** The bodies, while the scene has any. */
  get bodies(): RigidBodies | undefined {
    return this.rigid;
  }

  /** Makes, updates or drops each source's data; true when buffers changed and the passes must rebind. */
  write(features: StepFeatures, constants: DerivedConstants, params: SphParameters): boolean {
    let changed = this.walls.write(features, constants);
    if (features.bodies) {
      this.rigid ??= new RigidBodies(this.device, this.registry, this.cellsPerH);
      changed = this.rigid.write(features, constants, params) || changed;
    } else if (this.rigid) {
      this.rigid.destroy();
      this.rigid = undefined;
      changed = true;
    }
    return changed;
  }

  /** What the passes bind of the bodies, with the solver's pressure buffer their forces read. */
  bodyResources(pressure: () => GPUBuffer): BodyResources | undefined {
    return this.rigid?.resources(pressure());
  }

  /** The passes the sources add after the solver's (the bodies' forces and step). */
  createStages(features: StepFeatures): Promise<SimStage[]> {
    return this.rigid?.createStages(features) ?? Promise.resolve([]);
  }

  /** New particles: the bodies start again from their poses at t = 0. */
  restart(): void {
    this.rigid?.restart();
  }

  destroy(): void {
    this.walls.destroy();
    this.rigid?.destroy();
    this.rigid = undefined;
  }
}
