// The presenter's clocks: the time elapsed since the talk started (start, pause, reset) and
// the time of day, both written the French way (« 12 min 05 s », « 14 h 05 »).

const two = (n: number) => String(n).padStart(2, '0');

/** « 5 s », « 12 min 05 s », « 1 h 02 min 05 s ». */
export function frDuration(ms: number): string {
  const s = Math.max(0, Math.floor(ms / 1000));
  const h = Math.floor(s / 3600);
  const m = Math.floor((s % 3600) / 60);
  const sec = s % 60;
  if (h) return `${h}\u00a0h ${two(m)}\u00a0min ${two(sec)}\u00a0s`;
  if (m) return `${m}\u00a0min ${two(sec)}\u00a0s`;
  return `${sec}\u00a0s`;
}

/** « 14 h 05 ». */
export function frClock(d: Date): string {
  return `${d.getHours()}\u00a0h\u00a0${two(d.getMinutes())}`;
}

export class Timer {
  private startedAt = 0;
  private before = 0;
  private running = false;

  constructor(private readonly root: HTMLElement) {
    root.querySelector('[data-timer="toggle"]')?.addEventListener('click', () => (this.running ? this.pause() : this.start()));
    root.querySelector('[data-timer="reset"]')?.addEventListener('click', () => this.reset());
    setInterval(() => this.show(), 1000);
    this.show();
  }

  get started(): boolean {
    return this.running || this.before > 0;
  }

  elapsed(): number {
    return this.before + (this.running ? performance.now() - this.startedAt : 0);
  }

  start(): void {
    if (this.running) return;
    this.running = true;
    this.startedAt = performance.now();
    this.show();
  }

  pause(): void {
    if (!this.running) return;
    this.before = this.elapsed();
    this.running = false;
    this.show();
  }

  reset(): void {
    this.before = 0;
    this.startedAt = performance.now();
    this.show();
  }

  private show(): void {
    const ms = this.elapsed();
    const el = this.root.querySelector<HTMLTimeElement>('.presenter-elapsed');
    if (el) {
      el.textContent = frDuration(ms);
      el.dateTime = `PT${Math.floor(ms / 1000)}S`;
    }
    const clock = this.root.querySelector<HTMLTimeElement>('.presenter-clock');
    if (clock) {
      const now = new Date();
      clock.textContent = frClock(now);
      clock.dateTime = `${two(now.getHours())}:${two(now.getMinutes())}`;
    }
    const toggle = this.root.querySelector<HTMLButtonElement>('[data-timer="toggle"]');
    if (toggle) {
      toggle.textContent = this.running ? 'Pause' : this.before ? 'Reprendre' : 'Démarrer';
      toggle.setAttribute('aria-pressed', String(this.running));
    }
  }
}
