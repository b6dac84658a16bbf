import { expect, it } from 'vitest';
import { usePage } from './harness/page.ts';

const page = usePage();

it('every uniform field packed on the host reads back in WGSL with the value written', async () => {
  const wrong = await page().run<Record<string, string[]>>('/tests/browser/fixtures/uniform-layouts.ts', 'wrongFields');
  expect(Object.keys(wrong).length).toBeGreaterThanOrEqual(4);
  for (const [struct, fields] of Object.entries(wrong)) expect(fields, struct).toEqual([]);
});
