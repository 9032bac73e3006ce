// What the server tests share: a small site in a temporary folder, raw HTTP over node:net
// (to send what fetch refuses to send, and to half-close), and the server as a child process.
import { spawn, type ChildProcessWithoutNullStreams } from 'node:child_process';
import fs from 'node:fs';
import net from 'node:net';
import os from 'node:os';
import path from 'node:path';
import type { Server } from 'node:http';
import { expect } from 'vitest';
import { serve } from '../../scripts/serve.mjs';

export interface RawResponse {
  /** null when no status line came before the connection closed or the time ran out */
  status: number | null;
  headers: Record<string, string>;
  body: Buffer;
  /** the first bytes received, for failure messages */
  head: string;
}

/**
 * Sends `request` as is on a fresh loopback connection and reads until the server closes it
 * (send `Connection: close`) or `timeoutMs` passes. `halfClose`: end our side right after
 * writing, as `curl` does not but some clients do.
 */
export function rawRequest(port: number, request: string | Buffer, { halfClose = false, timeoutMs = 5000 } = {}): Promise<RawResponse> {
  return new Promise((resolve) => {
    const chunks: Buffer[] = [];
    const socket = net.connect({ port, host: '127.0.0.1' }, () => {
      socket.write(request);
      if (halfClose) socket.end();
    });
    const timer = setTimeout(() => socket.destroy(), timeoutMs);
    socket.on('data', (d: Buffer) => chunks.push(d));
    socket.on('error', () => {});
    socket.on('close', () => {
      clearTimeout(timer);
      resolve(parseResponse(Buffer.concat(chunks)));
    });
  });
}

function parseResponse(all: Buffer): RawResponse {
  const split = all.indexOf('\r\n\r\n');
  const headText = (split < 0 ? all : all.subarray(0, split)).toString('latin1');
  const lines = headText.split('\r\n');
  const m = /^HTTP\/1\.[01] (\d{3})/.exec(lines[0] ?? '');
  const headers: Record<string, string> = {};
  for (const line of lines.slice(1)) {
    const i = line.indexOf(':');
    if (i > 0) headers[line.slice(0, i).trim().toLowerCase()] = line.slice(i + 1).trim();
  }
  return {
    status: m ? Number(m[1]) : null,
    headers,
    body: split < 0 ? Buffer.alloc(0) : all.subarray(split + 4),
    head: all.subarray(0, 120).toString('latin1'),
  };
}

/** A GET (or another method) for `target`, with `Connection: close`. */
export function requestText(target: string, { method = 'GET', headers = {} as Record<string, string>, body = '' } = {}): string {
  const extra = Object.entries(headers)
    .map(([k, v]) => `${k}: ${v}\r\n`)
    .join('');
  const length = body ? `Content-Length: ${Buffer.byteLength(body)}\r\n` : '';
  return `${method} ${target} HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n${extra}${length}\r\n${body}`;
}

/** Targets that crashed the old server (URIError or TypeError out of the handler). */
export const MALFORMED = ['/%', '/%zz', '/%c3', '/%ed%a0%80', '//[', 'http://[::1', '/chapitre-2/slerp/100%', '/%00', '/a%2f..%2f..%2f%00'];

/** Deterministic bytes (a linear congruential generator), so that ranges are checked byte for byte. */
export function bytes(n: number, seed = 7): Buffer {
  const b = Buffer.alloc(n);
  let x = seed;
  for (let i = 0; i < n; i++) {
    x = (Math.imul(x, 1103515245) + 12345) >>> 0;
    b[i] = x >>> 24;
  }
  return b;
}

export interface Fixture {
  /** the temporary folder: site/ and outside/ */
  top: string;
  site: string;
  secret: string;
  big: Buffer;
  css: string;
  remove(): void;
}

/**
 * A small site: a home page, a 404 page, a lesson folder, a 300 KB binary, a stylesheet, an
 * empty file, a symlink to a page inside the site, and two symlinks to a secret outside it.
 */
export function makeSite(): Fixture {
  const top = fs.mkdtempSync(path.join(os.tmpdir(), 'maths3d-serveur-'));
  const site = path.join(top, 'site');
  const outside = path.join(top, 'outside');
  fs.mkdirSync(path.join(site, 'chapitre-2/slerp'), { recursive: true });
  fs.mkdirSync(path.join(site, 'assets'));
  fs.mkdirSync(outside);
  const secret = 'SECRET hors du site';
  fs.writeFileSync(path.join(outside, 'secret.txt'), secret);
  fs.writeFileSync(path.join(site, 'index.html'), '<!doctype html><title>Accueil</title><p>Accueil du cours</p>');
  fs.writeFileSync(path.join(site, '404.html'), '<!doctype html><title>Introuvable</title><p>Page introuvable (404)</p>');
  fs.writeFileSync(path.join(site, 'chapitre-2/slerp/index.html'), '<!doctype html><title>Slerp</title><p>Leçon slerp</p>');
  const big = bytes(300_000);
  fs.writeFileSync(path.join(site, 'assets/big.bin'), big);
  const css = 'body { margin: 0; }\n'.repeat(2000);
  fs.writeFileSync(path.join(site, 'assets/style.css'), css);
  fs.writeFileSync(path.join(site, 'assets/empty.txt'), '');
  fs.symlinkSync(path.join(site, 'index.html'), path.join(site, 'alias.html'));
  fs.symlinkSync(outside, path.join(site, 'fuite'));
  fs.symlinkSync(path.join(outside, 'secret.txt'), path.join(site, 'fuite.txt'));
  return { top, site, secret, big, css, remove: () => fs.rmSync(top, { recursive: true, force: true }) };
}

export interface Child {
  child: ChildProcessWithoutNullStreams;
  url: string;
  port: number;
  output(): string;
  /** whether the process is still running */
  alive(): boolean;
  stop(): Promise<void>;
}

/** Runs `node <script> ...args` in `cwd` and waits for the address it prints (or its exit). */
export function startChild(script: string, args: string[], cwd: string, timeoutMs = 20_000): Promise<Child> {
  const child = spawn(process.execPath, [script, ...args], { cwd });
  let out = '';
  child.stdout.on('data', (d) => (out += d));
  child.stderr.on('data', (d) => (out += d));
  return new Promise((resolve, reject) => {
    const timer = setTimeout(() => {
      child.kill();
      reject(new Error(`${script} n’a affiché aucune adresse en ${timeoutMs} ms ; sortie :\n${out}`));
    }, timeoutMs);
    const onData = () => {
      const m = out.match(/http:\/\/127\.0\.0\.1:(\d+)\/\S*/);
      if (!m) return;
      clearTimeout(timer);
      child.stdout.off('data', onData);
      resolve({
        child,
        url: m[0],
        port: Number(m[1]),
        output: () => out,
        alive: () => child.exitCode === null && child.signalCode === null,
        stop: () =>
          new Promise((r) => {
            if (child.exitCode !== null || child.signalCode !== null) return r();
            child.once('exit', () => r());
            child.kill();
          }),
      });
    };
    child.stdout.on('data', onData);
    child.once('exit', (code, signal) => {
      clearTimeout(timer);
      reject(new Error(`${script} s’est arrêté (code ${code}, signal ${signal}) avant d’afficher une adresse ; sortie :\n${out}`));
    });
  });
}

/** `serve()` on a free loopback port, with its address and port. */
export async function startServer(options: Record<string, unknown>): Promise<{ server: Server; url: string; port: number }> {
  const { server, url } = (await serve({ ...options, port: 0 })) as { server: Server; url: string };
  return { server, url, port: Number(new URL(url).port) };
}

/** Closes the server and every connection it still holds. */
export function stopServer(server: Server): Promise<void> {
  server.closeAllConnections();
  return new Promise((r) => server.close(() => r()));
}

/** `status` and, when it differs, the first bytes that came instead. */
export function expectStatus(r: RawResponse, expected: number, what: string): void {
  expect(r.status, `${what}: expected ${expected}, got ${r.status}; the server sent: ${JSON.stringify(r.head)}`).toBe(expected);
}
