import type { AddressInfo } from 'node:net';
import { createServer, type ViteDevServer } from 'vite';

/** The app served by Vite's dev server on 127.0.0.1, on a free port the OS picks. */
export interface AppServer {
  readonly url: string;
  close(): Promise<void>;
}

export async function startDevServer(): Promise<AppServer> {
  const server: ViteDevServer = await createServer({
    configFile: new URL('../../vite.config.ts', import.meta.url).pathname,
    server: { host: '127.0.0.1', port: 0, strictPort: false, hmr: false, watch: null },
    logLevel: 'warn',
    clearScreen: false,
  });
  await server.listen();
  const address = server.httpServer?.address() as AddressInfo | null;
  if (!address) throw new Error('Vite dev server did not report its address');
  return { url: `http://127.0.0.1:${address.port}`, close: () => server.close() };
}
