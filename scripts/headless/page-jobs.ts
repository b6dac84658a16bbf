/**
 * Page calls of bounded length for the headless tools (bench/lib/headless.ts): a call of a
 * module's export starts as a job in the page, and the tool then waits for it in polls of at most
 * a few seconds each, so no single call over the browser's protocol lasts long enough to time out,
 * however long the job runs (a report's largest case, a long clip on a slow machine).
 */
type JobState = { readonly done: false } | { readonly done: true; readonly result?: unknown; readonly error?: string };

const jobs = new Map<number, Promise<JobState>>();
let nextJob = 0;

/** Starts `exportName(arg)` of the module at `modulePath`; returns the job's id at once. */
export function startJob(modulePath: string, exportName: string, arg: unknown): number {
  const id = nextJob++;
  const run = (async (): Promise<JobState> => {
    try {
      const module = (await import(/* @vite-ignore */ modulePath)) as Record<string, unknown>;
      const exported = module[exportName];
      if (typeof exported !== 'function') return { done: true, error: `${modulePath} has no export ${exportName}` };
      return { done: true, result: await (exported as (a: unknown) => unknown)(arg) };
    } catch (error) {
      return { done: true, error: error instanceof Error ? (error.stack ?? error.message) : String(error) };
    }
  })();
  jobs.set(id, run);
  return id;
}

/** The job's outcome, or `{ done: false }` if it has not finished within `seconds`. */
export async function pollJob(id: number, seconds: number): Promise<JobState> {
  const job = jobs.get(id);
  if (!job) return { done: true, error: `no page job ${id}` };
  const state = await Promise.race([job, new Promise<JobState>((resolve) => setTimeout(() => resolve({ done: false }), 1000 * seconds))]);
  if (state.done) jobs.delete(id);
  return state;
}
