import type { FluidApp } from './fluid-app.ts';
import type { ElementMessages } from './element-messages.ts';
import { errorText } from './error-text.ts';
import { particleDownload } from './particle-export.ts';
import type { ParticleFileFormat } from './particle-files.ts';
import { seriesDownload } from './series-export.ts';
import type { RecordOptions } from './video-recording.ts';

/** A file the panel asks the element for: the particles of the step, a clip, the live validation's time series. */
export type FileRequest =
  | { readonly kind: 'particles'; readonly format: ParticleFileFormat }
  | { readonly kind: 'clip'; readonly seconds: number; readonly fps: number }
  | { readonly kind: 'series' };

/** Hands `blob` to the browser as a download named `name`. */
export function saveFile(blob: Blob, name: string): void {
  const anchor = document.createElement('a');
  anchor.href = URL.createObjectURL(blob);
  anchor.download = name;
  anchor.click();
  setTimeout(() => URL.revokeObjectURL(anchor.href), 0);
}

/**
 * Makes the file asked for and saves it; a clip shows its progress in the hint and says where it
 * stands when it ends. A failure is told on the element, naming what could not be made.
 */
export async function saveRequested(app: FluidApp, request: FileRequest, messages: ElementMessages): Promise<void> {
  try {
    if (request.kind === 'particles') {
      const { blob, name } = await particleDownload(app.simulation, app.params, request.format);
      saveFile(blob, name);
    } else if (request.kind === 'series') {
      const { blob, name } = seriesDownload(app);
      saveFile(blob, name);
    } else {
      const options: RecordOptions = {
        seconds: request.seconds,
        fps: request.fps,
        onProgress: (p) => messages.hint.show(`recording: frame ${p.frame} of ${p.frames} (t = ${p.simTime.toFixed(2)} s)`),
      };
      const blob = await app.record(options);
      saveFile(blob, `${app.params.scene}-${request.seconds}s-${request.fps}fps.webm`);
      messages.hint.show(`recorded ${request.seconds} s at ${request.fps} fps (${(blob.size / 1e6).toFixed(1)} MB)`);
    }
  } catch (error) {
    const what = request.kind === 'particles' ? 'The particles could not be exported' : request.kind === 'clip' ? 'The clip could not be recorded' : 'The time series could not be saved';
    messages.error(`${what}: ${errorText(error)}`);
  }
}
