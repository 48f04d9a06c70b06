import { defineConfig } from 'vite';

// The app is a static bundle: index.html, one JS chunk (three.js and the
// app), a lazily loaded GLTFLoader chunk for the debug hook, and the wasm
// module as an asset (imported with `?url`, so the production build hashes
// and copies it).
export default defineConfig({
  base: './',
  // splitter-glass is linked from packages/ (file:), which has its own
  // three for its tests: the app and the package must share one three.
  resolve: {
    dedupe: ['three'],
  },
  build: {
    target: 'es2022',
    outDir: 'dist',
    emptyOutDir: true,
    chunkSizeWarningLimit: 1200,
  },
  preview: {
    host: '127.0.0.1',
  },
});
