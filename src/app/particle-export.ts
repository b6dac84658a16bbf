import { solverOf } from '../physics/parameters.ts';
import type { ParamValues } from '../params/schema.ts';
import { SCENES } from '../scenes/catalog.ts';
import { readStateAndPressure } from '../sim/probe.ts';
import type { Simulation } from '../sim/simulation.ts';
import { PARTICLE_FILE_FORMATS, PARTICLE_FILE_TYPES, particleFile, type ParticleFileFormat } from './particle-files.ts';

/**
 * The particles of the current step as a file (src/app/particle-files.ts): read back once (a user's
 * action, not every frame), position, velocity, density and the pressure of the same step.
 */
export async function exportParticles(simulation: Simulation, values: Readonly<ParamValues>, format: ParticleFileFormat): Promise<Blob> {
  return (await particleDownload(simulation, values, format)).blob;
}

/** The export and the name a download of it gets: the scene, the simulated time in ms, the format. */
export async function particleDownload(simulation: Simulation, values: Readonly<ParamValues>, format: ParticleFileFormat): Promise<{ blob: Blob; name: string }> {
  if (!(PARTICLE_FILE_FORMATS as readonly string[]).includes(format)) throw new TypeError(`export: the format must be one of ${PARTICLE_FILE_FORMATS.join(', ')}, got ${String(format)}`);
  const state = await readStateAndPressure(simulation);
  const time = state.step.time;
  const description = `${SCENES[values.scene].title}, ${solverOf(simulation.parameters)}, ${state.count} particles, seed ${values.seed}`;
  const data = particleFile(format, { ...state, time, description });
  return { blob: new Blob([data], { type: PARTICLE_FILE_TYPES[format] }), name: `${values.scene}-t${Math.round(time * 1000)}ms.${format}` };
}
