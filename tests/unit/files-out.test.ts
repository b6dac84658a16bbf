import { describe, expect, it } from 'vitest';
import { LiveSeries } from '../../src/app/live-series.ts';
import { checkRecordOptions, clipFrames, stepsToReach } from '../../src/app/video-recording.ts';
import { pagePoster } from '../../src/app/poster.ts';

describe('the live validation\'s time series', () => {
  it('writes a header with units and a row per reading, each number read back exactly', () => {
    const series = new LiveSeries();
    series.add({ kind: 'dam-break', time: 0.1, T: 1.3101, Z: 1.2, experimentZ: 1.19, columnHeight: 0.1 });
    series.add({ kind: 'dam-break', time: 0.2 + 1e-9, T: 2.62, Z: 1.9, experimentZ: null, columnHeight: 0.08 });
    const [header, ...rows] = series.csv().trim().split('\n');
    expect(header).toBe('t_s,T,Z,Z_martin_moyce_1952,column_height_m');
    // A number is written as JavaScript's shortest round-trip form; a missing one (no experiment there) as an empty field.
    expect(rows).toEqual(['0.1,1.3101,1.2,1.19,0.1', `${0.2 + 1e-9},2.62,1.9,,0.08`]);
    expect(Number(rows[1].split(',')[0])).toBe(0.2 + 1e-9);
  });

  it('starts again when the readings change kind or bodies, and keeps at most MAX_ROWS', () => {
    const series = new LiveSeries();
    series.add({ kind: 'dam-break', time: 0.1, T: 1, Z: 1, experimentZ: 1, columnHeight: 0.1 });
    const body = (label: string, time: number) => ({ kind: 'bodies' as const, time, bodies: [{ label, fixed: true, force: [1, 2, 3], torque: [0.1, 0.2, 0.3], height: 0.05, speed: 0 }], history: [], peak: 0 });
    series.add(body('box', 0.2));
    expect(series.columns).toEqual(['t_s', 'box_Fx_N', 'box_Fy_N', 'box_Fz_N', 'box_Tx_Nm', 'box_Ty_Nm', 'box_Tz_Nm', 'box_y_m', 'box_speed_m_s']);
    expect(series.csv().split('\n')[1]).toBe('0.2,1,2,3,0.1,0.2,0.3,0.05,0');
    expect(series.length).toBe(1);
    series.add(body('light box', 0.3));
    expect(series.columns?.[1]).toBe('light_box_Fx_N');
    expect(series.length).toBe(1);
    for (let k = 0; k < LiveSeries.MAX_ROWS + 5; k++) series.add(body('light box', k));
    expect(series.length).toBe(LiveSeries.MAX_ROWS);
    expect(series.csv().split('\n')[1].startsWith('5,')).toBe(true);
    series.clear();
    expect(series.csv()).toBe('');
  });
});

describe('frame-exact clips', () => {
  it('have fps × seconds frames, the first at the start', () => {
    expect(clipFrames(2, 30)).toBe(60);
    expect(clipFrames(0.5, 30)).toBe(15);
    expect(clipFrames(0.01, 30)).toBe(1);
  });

  it('step to each frame\'s time without passing it by more than one step', () => {
    // A fixed dt lands on the frame in one round, float32 clock rounding included.
    expect(stepsToReach({ time: 0, dt: 0.001, maxDt: 0.001 }, 1 / 30)).toBe(33);
    expect(stepsToReach({ time: Math.fround(0.0333), dt: 0.001, maxDt: 0.001 }, 1 / 30)).toBe(0);
    expect(stepsToReach({ time: 0.1, dt: 5e-4, maxDt: 5e-4 }, 0.1 + 10 * 5e-4 - 1e-12)).toBe(10);
    // An adaptive dt below its maximum: no more steps than the largest dt allows, at least one.
    expect(stepsToReach({ time: 0, dt: 0.001, maxDt: 0.005 }, 1 / 30)).toBe(6);
    expect(stepsToReach({ time: 0.0331, dt: 0.001, maxDt: 0.005 }, 1 / 30)).toBe(0);
    expect(stepsToReach({ time: 0.03, dt: 0.001, maxDt: 0.005 }, 1 / 30)).toBe(1);
  });

  it('name a wrong option with what it must be', () => {
    expect(checkRecordOptions({ seconds: 2 })).toEqual({ seconds: 2, fps: 30 });
    expect(() => checkRecordOptions({ seconds: 0 })).toThrow(/seconds must be a number in 0\.1 … 600.*got 0/);
    expect(() => checkRecordOptions({ seconds: Number.NaN })).toThrow(/seconds must be/);
    expect(() => checkRecordOptions({ seconds: 1, fps: 0 })).toThrow(/fps must be a whole number in 1 … 120, got 0/);
    expect(() => checkRecordOptions('2 s')).toThrow(/options must be an object.*got string/);
  });
});

describe('posters', () => {
  it('are the URL\'s poster, else the scene\'s beside the page, and never a parameter of the simulation', () => {
    const base = 'https://course.example/sph/embed.html?scene=drop';
    expect(pagePoster(new URLSearchParams('scene=drop&k=400'), base)).toEqual({ params: new URLSearchParams('scene=drop&k=400'), poster: 'https://course.example/sph/posters/drop.jpg' });
    expect(pagePoster(new URLSearchParams('k=400'), base).poster).toBe('https://course.example/sph/posters/dam-break.jpg');
    expect(pagePoster(new URLSearchParams('scene=nope'), base).poster).toBe('https://course.example/sph/posters/dam-break.jpg');
    const named = pagePoster(new URLSearchParams('poster=clips/intro.webm&scene=drop'), base);
    expect(named.poster).toBe('https://course.example/sph/clips/intro.webm');
    expect(named.params.has('poster')).toBe(false);
  });
});
