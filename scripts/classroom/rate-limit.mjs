// Token buckets per client: each key may spend `burst` requests at once and earns
// `perSecond` back. The map is bounded, so a flood of new keys cannot grow memory.
const kMaxKeys = 10000;

/// { take(key) -> boolean } (false: wait before trying again).
export function createRateLimiter({ burst, perSecond, now = () => Date.now() }) {
  const buckets = new Map(); // key -> { tokens, at_ms }
  return {
    take(key) {
      const t = now();
      const b = buckets.get(key) ?? { tokens: burst, at_ms: t };
      b.tokens = Math.min(burst, b.tokens + ((t - b.at_ms) / 1000) * perSecond);
      b.at_ms = t;
      buckets.delete(key); // re-inserted last: the map's order is least recently used first
      if (buckets.size >= kMaxKeys) buckets.delete(buckets.keys().next().value);
      buckets.set(key, b);
      if (b.tokens < 1) return false;
      b.tokens -= 1;
      return true;
    },
  };
}
