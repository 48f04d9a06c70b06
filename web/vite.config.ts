import { defineConfig } from 'vite';

// The app is a static bundle: index.html, the app's chunks (three.js and
// the app), a lazily loaded GLTFLoader chunk for the debug hook, and the
// npm package's two entries, loaded at start (engine.ts imports them
// dynamically), each with its WebAssembly module inlined (splitter-glass
// ~0.43 MB, splitter-glass/physics ~1.5 MB: hence the chunk size limit).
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
    chunkSizeWarningLimit: 1600,
  },
  preview: {
    host: '127.0.0.1',
  },
});
