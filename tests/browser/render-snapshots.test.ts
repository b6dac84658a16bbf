import { describe, expect, it } from 'vitest';
import { usePage } from './harness/page.ts';
import { imageOf } from './harness/render.ts';
import { compareWithSnapshot } from './harness/snapshot.ts';
import type { RenderResult } from './fixtures/render.ts';
import { VIEW_MODES } from '../../src/render/settings.ts';

/** Maximum fraction of differing pixels (see harness/snapshot.ts for why it is not zero). */
const MAX_DIFF = 0.005;

describe('screenshots of the dam-break block after 400 steps, every view', () => {
  const page = usePage();

  it('match the reference images', async () => {
    const results = await page().run<RenderResult[]>(
      '/tests/browser/fixtures/render.ts',
      'renderViews',
      { width: 320, height: 240, steps: 400, settings: {} },
      VIEW_MODES.map((view) => ({ view })),
    );
    const outcomes = results.map((r, i) => compareWithSnapshot(`dam-break-400-${VIEW_MODES[i]}`, imageOf(r), MAX_DIFF));
    for (const o of outcomes) console.log(o.message);
    for (const o of outcomes) expect(o.diffFraction, o.message).toBeLessThanOrEqual(MAX_DIFF);
  });
});
