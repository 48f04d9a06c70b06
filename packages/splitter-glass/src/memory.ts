// A WebAssembly module's memory as the readout views see it (no glue
// types here: the published declarations must not reach the glue's).

/** The module's linear memory (the part of WebAssembly.Memory used here;
 * the ES2022 library does not declare it). */
export interface LinearMemory {
  readonly buffer: ArrayBuffer;
  grow(pages: number): number;
}

/** A module's memory, as readout views see it. */
export interface ModuleMemory {
  /** The memory as it is now. Views of it hold until it grows. */
  buffer(): ArrayBuffer;
  /** Detaches every view of the memory (a zero-page grow gives it a new
   * buffer and detaches the old one, so a view left behind reads as
   * empty instead of as whatever is written there next). */
  detach(): void;
}

/** Wraps a module's `memory` export as a `ModuleMemory`. */
export function moduleMemory(memory: LinearMemory): ModuleMemory {
  return { buffer: () => memory.buffer, detach: () => void memory.grow(0) };
}
