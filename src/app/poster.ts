import { PARAMS, SCENE_IDS, type SceneId } from '../params/schema.ts';

/**
 * What takes the canvas's place where the simulation cannot run (no WebGPU, a device that will not
 * start): a picture or a looping clip of the same setup, named by <sph-fluid poster="…"> or by the
 * page, with the reason in a smaller card over it. `npm run posters` makes a picture per scene in
 * public/posters/, which the pages use by default.
 */
export class PosterView {
  readonly element: HTMLElement;
  private shownUrl: string | null = null;

  constructor(doc: Document) {
    this.element = doc.createElement('div');
    this.element.className = 'sph-poster';
    this.element.hidden = true;
  }

  /**
   * Shows `url`: a clip (looping, muted, inline) where its name ends in a video type, else a picture.
   * `failed` hears when it cannot be loaded (the poster then goes, and the full card comes back).
   */
  show(url: string, describe: string, failed: () => void): void {
    const doc = this.element.ownerDocument;
    const video = isVideo(url);
    const media = video ? doc.createElement('video') : doc.createElement('img');
    media.addEventListener('error', () => {
      console.warn(`fluid: the poster ${url} could not be loaded`);
      this.hide();
      failed();
    });
    if (media instanceof HTMLVideoElement) Object.assign(media, { muted: true, loop: true, autoplay: true, playsInline: true });
    else media.alt = describe;
    media.src = url;
    this.element.replaceChildren(media);
    this.element.hidden = false;
    this.shownUrl = url;
  }

  hide(): void {
    this.element.hidden = true;
    this.element.replaceChildren();
    this.shownUrl = null;
  }

  /** The poster shown now and whether it is a clip, or null. */
  get shown(): { readonly url: string; readonly video: boolean } | null {
    return this.shownUrl === null ? null : { url: this.shownUrl, video: isVideo(this.shownUrl) };
  }
}

function isVideo(url: string): boolean {
  return /\.(webm|mp4|m4v|ogv|mov)([?#]|$)/i.test(url);
}

/** Where `npm run posters` puts a scene's poster, relative to the page's own directory. */
export function scenePosterPath(scene: SceneId): string {
  return `posters/${scene}.jpg`;
}

/**
 * A page's URL parameters without `poster` (a page setting, not a parameter of the simulation),
 * and the poster to show: the one `poster` names, else the poster of the scene the URL asks for
 * (or the default scene's), beside the page.
 */
export function pagePoster(search: URLSearchParams, base: string): { params: URLSearchParams; poster: string } {
  const params = new URLSearchParams(search);
  const named = params.get('poster');
  params.delete('poster');
  const scene = params.getAll('scene').pop();
  const id: SceneId = (SCENE_IDS as readonly string[]).includes(scene ?? '') ? (scene as SceneId) : PARAMS.scene.default;
  return { params, poster: new URL(named ?? scenePosterPath(id), base).href };
}
