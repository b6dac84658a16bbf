import { ALL_FORMATS, BufferSource, Input } from 'mediabunny';
import { describe, expect, it } from 'vitest';
import { usePage } from './harness/page.ts';

/**
 * What leaves the page: frame-exact WebM clips (npm run shot -- --video, and fluid.record) read back
 * with mediabunny's demuxer, and the live validation's time series as CSV.
 */
const FIXTURE = '/tests/browser/fixtures/files-out.ts';

/** The clip's frame count, duration [s], codec and size, read from the WebM itself. */
async function readClip(base64: string): Promise<{ frames: number; duration: number; codec: string | null; width: number; height: number }> {
  const input = new Input({ formats: ALL_FORMATS, source: new BufferSource(Buffer.from(base64, 'base64')) });
  const track = await input.getPrimaryVideoTrack();
  if (!track) throw new Error('the WebM has no video track');
  const stats = await track.computePacketStats();
  return { frames: stats.packetCount, duration: await input.computeDuration(), codec: track.codec, width: track.displayWidth, height: track.displayHeight };
}

// WebM stores times in milliseconds (its default timecode scale), so 1/30 s rounds: the clip's
// duration is its length within 1 ms.
const TIMECODE_S = 1e-3;

describe('files out of the page', () => {
  const page = usePage();

  it('npm run shot -- --video makes a frame-exact WebM of the dam break: fps × seconds frames, that long', async () => {
    const r = await page().run<{ webm: string; frames: number; simTime: number; steps: number; maxDt: number }>(FIXTURE, 'shotVideo', 0.5, 30);
    const clip = await readClip(r.webm);
    console.log(`shot --video: ${clip.frames} frames, ${clip.duration} s, ${clip.codec} ${clip.width}×${clip.height}; last frame at t = ${r.simTime} s after ${r.steps} steps`);
    expect(clip.frames).toBe(15);
    expect(r.frames).toBe(15);
    expect(Math.abs(clip.duration - 0.5)).toBeLessThanOrEqual(TIMECODE_S);
    expect([clip.width, clip.height]).toEqual([160, 96]);
    // The last frame shows t = 14/30 s: its steps end within one step (at most the largest dt) of it.
    expect(Math.abs(r.simTime - 14 / 30)).toBeLessThan(r.maxDt);
  });

  it('fluid.record() records the app\'s canvas frame-exact, keeps it paused, and names a wrong option', async () => {
    const r = await page().run<{ webm: string; before: number; after: number; paused: boolean; wrong: string[]; frameAdvances: boolean }>(FIXTURE, 'appRecord', 0.2, 30);
    const clip = await readClip(r.webm);
    console.log(`record(): ${clip.frames} frames, ${clip.duration} s, ${clip.codec}; clock ${r.before} → ${r.after} s`);
    expect(clip.frames).toBe(6);
    expect(Math.abs(clip.duration - 0.2)).toBeLessThanOrEqual(TIMECODE_S);
    // The last frame is at 5/30 s; the clock ends within one step of it (the dam break's dt ≤ 5 ms).
    expect(Math.abs(r.after - r.before - 5 / 30)).toBeLessThan(5e-3);
    expect(r.paused).toBe(true);
    expect(r.frameAdvances).toBe(true);
    expect(r.wrong[0]).toMatch(/seconds must be a number in 0\.1 … 600.*got 0/);
    expect(r.wrong[1]).toMatch(/fps must be a whole number in 1 … 120.*got 2\.5/);
    expect(r.wrong[2]).toMatch(/options must be an object.*got null/);
  });

  it('fluid.record() goes on through a reset mid-clip, from the refilled fluid\'s clock', async () => {
    const r = await page().run<{ webm: string; after: number; frames: number }>(FIXTURE, 'appRecordWithReset', 0.2, 30, 3);
    const clip = await readClip(r.webm);
    console.log(`record() through a reset: ${clip.frames} frames, ${clip.duration} s; the refilled fluid's clock at the end ${r.after} s`);
    expect(clip.frames).toBe(6);
    expect(r.frames).toBe(6);
    // Frames 3 … 5 from the refilled fluid's t = 0: the last at 2/30 s of its clock, within one step (dt ≤ 5 ms).
    expect(Math.abs(r.after - 2 / 30)).toBeLessThan(5e-3);
  });

  it('the live validation\'s time series comes out as CSV: a header with units, rows in simulated time', async () => {
    const csv = await page().run<string>(FIXTURE, 'seriesCsv', 2500);
    const [header, ...rows] = csv.trim().split('\n');
    console.log(`series: ${rows.length} rows; ${header}`);
    expect(header).toBe('t_s,T,Z,Z_martin_moyce_1952,column_height_m');
    expect(rows.length).toBeGreaterThanOrEqual(2);
    const table = rows.map((r) => r.split(',').map((v) => (v === '' ? Number.NaN : Number(v))));
    for (const row of table) expect(row).toHaveLength(5);
    const times = table.map((r) => r[0]);
    for (let k = 1; k < times.length; k++) expect(times[k]).toBeGreaterThan(times[k - 1]);
    // The front starts at the column's width (Z = 1) and the column at its height (2a = 0.114 m).
    for (const row of table) {
      expect(row[2]).toBeGreaterThanOrEqual(0.9);
      expect(row[4]).toBeGreaterThan(0);
      expect(row[4]).toBeLessThan(0.125);
    }
  });
});
