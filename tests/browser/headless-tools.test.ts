import { describe, expect, it } from 'vitest';
import { withHeadlessPage } from '../../bench/lib/headless.ts';

/**
 * The headless tools' page calls (npm run shot, report, bench): a call longer than one poll is
 * waited for in several bounded protocol calls; one that falls silent, or fails, ends with why.
 * Short polls here (0.25 s) stand for the tools' 10 s; the tools' own browser, on SwiftShader.
 */
const JOBS = '/tests/browser/fixtures/page-jobs.ts';
const page = { pagePath: '/scripts/headless/page.html', pollSeconds: 0.25, silenceSeconds: 1 };

describe('headless page calls', () => {
  it('a call that outlasts many polls still returns its result', async () => {
    const started = Date.now();
    const result = await withHeadlessPage(page, (call) => call<string>(JOBS, 'talkativeJob', 1500));
    expect(result).toBe('finished');
    expect(Date.now() - started).toBeGreaterThan(1500);
  });

  it('a call that shows no progress ends with that reason, and a failing one with its error', async () => {
    await withHeadlessPage(page, async (call) => {
      await expect(call(JOBS, 'silentJob', null)).rejects.toThrow(/silentJob has shown no progress for 1 s/);
      await expect(call(JOBS, 'failingJob', null)).rejects.toThrow(/failingJob failed in the page: RangeError: the job itself failed/);
    });
  });
});
