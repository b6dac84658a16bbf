import { PNG } from 'pngjs';

/** A decoded RGBA image. */
export interface Image {
  readonly width: number;
  readonly height: number;
  readonly data: Uint8Array;
}

export function decodePng(bytes: Uint8Array): Image {
  const png = PNG.sync.read(Buffer.from(bytes));
  return { width: png.width, height: png.height, data: new Uint8Array(png.data.buffer, png.data.byteOffset, png.data.length) };
}

export function encodePng(image: Image): Buffer {
  const png = new PNG({ width: image.width, height: image.height });
  png.data = Buffer.from(image.data);
  return PNG.sync.write(png);
}

export function pixel(image: Image, x: number, y: number): [number, number, number, number] {
  const i = 4 * (y * image.width + x);
  return [image.data[i], image.data[i + 1], image.data[i + 2], image.data[i + 3]];
}

/** Pixels of a screenshot that are water-blue (blue clearly above red and green). */
export function bluePixelCount(png: Uint8Array): number {
  const shot = decodePng(png);
  let blue = 0;
  for (let i = 0; i < shot.data.length; i += 4) if (shot.data[i + 2] > shot.data[i] + 40 && shot.data[i + 2] > shot.data[i + 1] + 10) blue++;
  return blue;
}
