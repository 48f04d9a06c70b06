// Who gets the keyboard. Keys belong to the simulator except while a text
// or number field is being typed in. Buttons, checkboxes and lists give the
// focus back as soon as they are used: a focused button would otherwise
// take Space (pressing itself again) and keep the keys from the page.

const TEXT_INPUTS = new Set(['text', 'number', 'search', 'email', 'password', 'tel', 'url']);

/** True for a field that takes typed text (lil-gui's number boxes are text inputs). */
export function isTextField(t: EventTarget | null): boolean {
  if (t instanceof HTMLTextAreaElement) return true;
  if (t instanceof HTMLInputElement) return TEXT_INPUTS.has(t.type);
  return t instanceof HTMLElement && t.isContentEditable;
}

/** True while the event's key goes into a text field being typed in. */
export function isTyping(e: Event): boolean {
  return isTextField(e.target);
}

/**
 * Gives the keyboard back to the page after any use of a control inside
 * `root` other than typing in a text field; Enter or Escape in a text
 * field ends the typing.
 */
export function releaseFocus(root: HTMLElement, signal?: AbortSignal): void {
  const release = (): void => {
    const active = document.activeElement;
    if (active instanceof HTMLElement && root.contains(active) && !isTextField(active)) active.blur();
  };
  const opts = { signal };
  root.addEventListener('click', release, opts);
  root.addEventListener('change', release, opts);
  root.addEventListener('pointerup', release, opts);
  root.addEventListener(
    'keydown',
    (e) => {
      if (isTextField(e.target) && (e.key === 'Enter' || e.key === 'Escape')) {
        (e.target as HTMLElement).blur();
      } else if (!isTextField(e.target) && e.target instanceof HTMLElement && root.contains(e.target)) {
        // A control still focused (keyboard navigation): the key is the page's.
        if (e.key === ' ' || e.key === 'Enter') e.preventDefault();
        e.target.blur();
      }
    },
    opts,
  );
}
