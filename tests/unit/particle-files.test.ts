import { describe, expect, it } from 'vitest';
import { PARTICLE_FILE_FORMATS, float32Text, particleFile, type ParticleTable } from '../../src/app/particle-files.ts';
import { readCsv, readPly, readVtp, type ReadParticles } from '../support/particle-readers.ts';

/** Three particles whose values need every float32 digit (and a negative zero, a subnormal-sized speed). */
function table(): ParticleTable {
  const f = (values: number[]) => Float32Array.from(values);
  return {
    count: 3,
    positions: f([0.1, 0.2, 0.30000001, 0, 1 / 3, 2 / 3, 1e-7, 123.456, 0.05715, -0.0, 0.5, 7]),
    velocities: f([-1.5, 2.25, 1e-30, 0, 3.4e38, -2 / 7, 0, 0.001, -0.0001, 0, 0, 0]),
    ids: Uint32Array.from([7, 0, 4_194_303]),
    density: f([998.7654321, 1000, 1003.25]),
    pressure: f([-12.5, 0, 2.5e5 / 3]),
    time: 0.125,
    description: 'a test table',
  };
}

function read(format: (typeof PARTICLE_FILE_FORMATS)[number], data: Uint8Array | string): ReadParticles {
  if (format === 'ply') return readPly(data as Uint8Array);
  return format === 'csv' ? readCsv(data as string) : readVtp(data as string);
}

describe('particle files (PLY, CSV, VTK PolyData)', () => {
  it('each format reads back to the same float32 values and ids, bit for bit', () => {
    const t = table();
    for (const format of PARTICLE_FILE_FORMATS) {
      const back = read(format, particleFile(format, t));
      expect(back.count, format).toBe(3);
      expect([...back.ids], format).toEqual([...t.ids]);
      for (let i = 0; i < 3; i++) {
        expect([back.columns.x[i], back.columns.y[i], back.columns.z[i]], `${format} position ${i}`).toEqual([...t.positions.subarray(4 * i, 4 * i + 3)]);
        expect([back.columns.vx[i], back.columns.vy[i], back.columns.vz[i]], `${format} velocity ${i}`).toEqual([...t.velocities.subarray(4 * i, 4 * i + 3)]);
      }
      expect([...back.columns.density], format).toEqual([...t.density]);
      expect([...back.columns.pressure], format).toEqual([...t.pressure]);
    }
  });

  it('writes each float32 in the fewest digits that read back to it', () => {
    expect(float32Text(0.1)).toBe('0.1');
    expect(float32Text(1 / 3)).toBe('0.33333334');
    expect(Math.fround(Number(float32Text(Math.fround(0.30000001))))).toBe(Math.fround(0.30000001));
    expect(float32Text(1000)).toBe('1000');
  });

  it('the PLY header names the columns and the count; the VTP is a PolyData of one vertex cell per particle', () => {
    const ply = new TextDecoder().decode((particleFile('ply', table()) as Uint8Array).subarray(0, 400));
    expect(ply).toMatch(/^ply\nformat binary_little_endian 1.0\ncomment a test table\ncomment time 0.125 s\nelement vertex 3\nproperty float x\n/);
    expect(ply).toMatch(/property float pressure\nproperty uint id\nend_header\n/);
    const vtp = particleFile('vtp', table()) as string;
    expect(vtp).toMatch(/<VTKFile type="PolyData"/);
    expect(vtp).toMatch(/<Piece NumberOfPoints="3" NumberOfVerts="3"/);
    expect(vtp).toMatch(/Name="offsets" format="ascii">1 2 3</);
  });
});
