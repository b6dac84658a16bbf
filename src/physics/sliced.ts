/**
 * Long CPU jobs cut into slices (the lattice fill, the particle upload), so that a page's main
 * thread can paint and answer input while one runs: a job is a generator that yields wherever it
 * may pause, and returns its result. It yields its progress (0 … 1), or a wait: something it must
 * not outrun, such as the GPU process taking in what was written before more is (each write into
 * a full channel would block the main thread until the GPU process makes room). The same job runs
 * to the end at once (runNow: tests, tools, Node; it does not wait) or pausing into the event loop
 * whenever a slice has run its time, and at each wait (runSliced: the app's start); where it
 * pauses changes nothing of what it computes.
 */
export type Pause = number | (() => PromiseLike<unknown>);
export type Sliced<T> = Generator<Pause, T, undefined>;

/**
 * How long a slice runs before the job pauses [ms]: well under the 50 ms from which the browser
 * counts a task as long, so that frames and input get their turn between two slices.
 */
export const SLICE_MS = 20;

/** Runs a job to the end without pausing. */
export function runNow<T>(job: Sliced<T>): T {
  for (;;) {
    const step = job.next();
    if (step.done) return step.value;
  }
}

/**
 * Runs a job, pausing into the event loop (a macrotask, so that rendering and input come first)
 * whenever a slice has run `sliceMs`, and for each wait it yields. Once the job has run longer than
 * one slice, `onProgress` hears its progress at each pause and at its end (1): a job that fits one
 * slice says nothing.
 */
export async function runSliced<T>(job: Sliced<T>, onProgress?: (fraction: number) => void, sliceMs = SLICE_MS): Promise<T> {
  const started = performance.now();
  let sliceStart = started;
  let progress = 0;
  let reported: number | undefined;
  const report = () => {
    if (performance.now() - started >= sliceMs && progress !== reported) onProgress?.((reported = progress));
  };
  for (;;) {
    const step = job.next();
    if (step.done) {
      if (reported !== undefined && reported < 1) onProgress?.(1);
      return step.value;
    }
    if (typeof step.value === 'function') {
      report();
      await step.value();
    } else {
      progress = step.value;
      if (performance.now() - sliceStart < sliceMs) continue;
      report();
      await nextTask();
    }
    sliceStart = performance.now();
  }
}

/**
 * Resolves in a new task of the event loop. A message rather than setTimeout: a timer is clamped
 * to 4 ms once nested, and to a second or more in a background tab, where a start should go on.
 */
export function nextTask(): Promise<void> {
  return new Promise((resolve) => {
    const channel = new MessageChannel();
    channel.port1.onmessage = () => {
      channel.port1.close();
      resolve();
    };
    channel.port2.postMessage(undefined);
  });
}

/** `job` as the part from `from` to `to` of a larger one: its progress (0 … 1) mapped into that range, its waits as they are. */
export function* within<T>(job: Sliced<T>, from: number, to: number): Sliced<T> {
  for (;;) {
    const step = job.next();
    if (step.done) return step.value;
    yield typeof step.value === 'number' ? from + (to - from) * step.value : step.value;
  }
}
