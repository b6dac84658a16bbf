import { readStepState } from '../sim/probe.ts';
import type { AppCore } from './app-core.ts';
import type { FrameEncoder } from './frame-encoder.ts';
import { VideoRecording, type RecordOptions } from './video-recording.ts';

/**
 * A frame-exact WebM of the app's canvas (src/app/video-recording.ts): the display loop stops
 * drawing and stepping while the recording steps the simulation to each frame's time and draws it
 * through the app's own frame encoder (the same view, overlay-free, with the stats and the blow-up
 * guard still read each frame). Afterwards the app runs or stays paused as before.
 */
export async function recordApp(core: AppCore, frames: FrameEncoder, canvas: HTMLCanvasElement, options: RecordOptions): Promise<Blob> {
  if (frames.holder !== null) throw new Error(`record: the app is busy with ${frames.holder}; one recording at a time`);
  const wasRunning = core.running;
  core.running = false;
  frames.hold('a recording');
  try {
    await core.gpu.device.queue.onSubmittedWorkDone();
    const clip = await VideoRecording.start(
      {
        canvas,
        // The simulation is read at each call: a change of scene mid-clip goes on in the new one.
        step: (steps) => core.simulation.step(steps),
        draw: () => frames.encode(0),
        clock: async () => ({ ...(await readStepState(core.simulation)), maxDt: core.setup.params.timeStep }),
        // A change mid-clip (a new scene, a reset) refills the fluid: the clip waits for it, then goes on.
        ready: async () => {
          while (core.refilling || !core.simulation.stepsReady) await new Promise((r) => setTimeout(r, 16));
          return core.run.generation;
        },
      },
      options,
    );
    try {
      await clip.advance();
      return await clip.finish();
    } catch (error) {
      await clip.cancel().catch(() => undefined);
      throw error;
    }
  } finally {
    frames.hold(null);
    core.running = wasRunning;
  }
}
