import type { SphParameters } from '../physics/parameters.ts';
import type { CameraMatrices } from '../render/camera.ts';
import type { FrameInputs } from '../render/renderer.ts';
import type { Simulation } from '../sim/simulation.ts';

/** What a frame draws of a simulation: its buffers, the tank, what the colour modes read of the parameters. */
export function frameInputs(simulation: Simulation, params: SphParameters, camera: CameraMatrices): FrameInputs {
  return {
    particles: simulation.state,
    camera,
    domain: params.domain,
    restDensity: params.restDensity,
    voxelSize: simulation.gridSpec.cellSize,
    stiffness: params.stiffness,
    restPressure: params.restPressure,
    grid: simulation.voxelOffsets,
  };
}
