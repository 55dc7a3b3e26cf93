package io.goalmanager.belief;

import java.util.Arrays;

/**
 * The facts of one functor by the value of one argument position, keyed by the value's hash: an
 * open-addressing table (linear probing, at most three quarters full, in {@link LongPages}) of
 * {@code long} words,
 * {@code hash << 32 | entry}, where the entry is one fact id ({@code id + 1}) or a bucket of
 * several ({@code -(bucket + 1)}).
 *
 * <p>Keys are hashes, not values: two values with the same hash share a bucket, which only adds
 * candidates that the caller's match rejects. So a lookup reads one word and never the value, and
 * most values (object names) name one fact and need no bucket at all.
 *
 * <p>A bucket lists its facts, each as its position in the functor's assertion order and its id
 * ({@link Bucket}), in that order. Removing a fact from a bucket only counts it out: its entry goes
 * stale (the fact's record no longer holds that position), which saves a write to a cold line per
 * change. Stale
 * entries go when the functor compacts its order (every bucket is rewritten then), or, for a
 * bucket where they outnumber the live ones two to one, at once.
 */
final class ArgIndex {
    private static final long LOW = 0xFFFFFFFFL;
    /** Stale entries per live one that make a bucket compact itself. */
    private static final int BUCKET_STALE = 2;

    private LongPages words;
    private int count;
    private Bucket[] buckets;
    private int[] freeBuckets;
    private int freeBucketCount;
    private int bucketCount;
    /**
     * Marks the buckets this index may change in place ({@link Bucket#owner}). A copy and the
     * index it was made from share their buckets: both take a new mark, so each copies a bucket
     * before it first changes it, and copying costs no bucket at all.
     */
    private Object token = new Object();

    ArgIndex() {
        this.words = new LongPages(8);
        this.buckets = new Bucket[4];
        this.freeBuckets = new int[4];
    }

    /** An independent copy sharing the table's pages and the buckets copy-on-write. */
    ArgIndex(ArgIndex from) {
        this.words = new LongPages(from.words);
        this.count = from.count;
        this.buckets = Arrays.copyOf(from.buckets, Math.max(4, from.bucketCount));
        from.token = new Object();
        this.freeBuckets = from.freeBuckets.clone();
        this.freeBucketCount = from.freeBucketCount;
        this.bucketCount = from.bucketCount;
    }

    /** Files fact {@code id}, at assertion-order position {@code pos}, under {@code key}. */
    void add(int key, int id, int pos, FactTable table) {
        int slot = find(key);
        if (slot < 0) {
            if ((count + 1) * 4L > words.capacity() * 3L) {
                grow();
            }
            insert(key, id + 1);
            return;
        }
        int entry = (int) words.get(slot);
        if (entry > 0) {
            // a second fact under this key: the two go to a bucket, the older first
            int b = newBucket();
            buckets[b].add(table.orderPos(entry - 1), entry - 1);
            buckets[b].add(pos, id);
            words.set(slot, ((long) key << 32) | ((-(b + 1)) & LOW));
        } else {
            writableBucket(-entry - 1).add(pos, id);
        }
    }

    /**
     * Counts fact {@code id} (at position {@code pos}) out from under {@code key}; with
     * {@code newest}, {@code pos} was the last position of the order and its entry is dropped.
     */
    void remove(int key, int id, int pos, boolean newest, FactTable table) {
        remove(key, homeWord(key), id, pos, newest, table);
    }

    /**
     * {@link #remove} with the word at the key's home slot read before ({@link #homeWord}), and no
     * change to this index since.
     */
    void remove(int key, long home, int id, int pos, boolean newest, FactTable table) {
        int slot = find(key, home);
        if (slot < 0) {
            return;
        }
        int entry = (int) words.get(slot);
        if (entry > 0) {
            if (entry - 1 == id) {
                delete(slot);
            }
            return;
        }
        int b = -entry - 1;
        Bucket list = writableBucket(b);
        list.removed(newest && list.span() > 0 && list.pos(list.span() - 1) == pos);
        if (list.live() == 0) {
            buckets[b] = null;
            if (freeBucketCount == freeBuckets.length) {
                freeBuckets = Arrays.copyOf(freeBuckets, freeBucketCount * 2);
            }
            freeBuckets[freeBucketCount++] = b;
            delete(slot);
        } else if (list.stale(BUCKET_STALE)) {
            list.compact(table);
        }
    }

    /** The facts under {@code key}: -1 for none, an id ({@code >= 0}) for one, else {@code -(bucket + 2)}. */
    int lookup(int key) {
        int slot = find(key);
        if (slot < 0) {
            return -1;
        }
        // one id as id + 1 becomes id; bucket b as -(b + 1) becomes -(b + 2)
        return (int) words.get(slot) - 1;
    }

    /** The bucket that {@link #lookup} named by {@code -(bucket + 2)}. */
    Bucket bucket(int looked) {
        return buckets[-looked - 2];
    }

    /** The order was compacted: every bucket's position {@code p} becomes {@code r.newPos(p)} (stale ones go). */
    void remap(Renumbering r) {
        for (int i = 0; i < bucketCount; i++) {
            if (buckets[i] != null) {
                writableBucket(i).remap(r);
            }
        }
    }

    /** Bucket {@code b}, to change: a bucket shared with a copy of this index is copied first. */
    private Bucket writableBucket(int b) {
        Bucket x = buckets[b];
        if (x.owner != token) {
            x = new Bucket(x, token);
            buckets[b] = x;
        }
        return x;
    }

    // ------------------------------------------------------------------ table

    /**
     * The word at the home slot of {@code key}. Read ahead of a {@link #remove} by a caller that
     * has other lookups to make first: at a million facts this word is a cache miss, and read
     * early the CPU waits for it and for the other lookups' misses at the same time.
     */
    long homeWord(int key) {
        return words.get(FactKey.home(key, words.capacity()));
    }

    private int find(int key) {
        return find(key, homeWord(key));
    }

    /** The slot of {@code key}, or -1; {@code first} is the word at its home slot. */
    private int find(int key, long first) {
        int cap = words.capacity();
        long w = first;
        for (int i = FactKey.home(key, cap); ; ) {
            if (w == 0) {
                return -1;
            }
            if ((int) (w >>> 32) == key) {
                return i;
            }
            i = i + 1 == cap ? 0 : i + 1;
            w = words.get(i);
        }
    }

    private void insert(int key, int entry) {
        int cap = words.capacity();
        int i = FactKey.home(key, cap);
        while (words.get(i) != 0) {
            i = i + 1 == cap ? 0 : i + 1;
        }
        words.set(i, ((long) key << 32) | (entry & LOW));
        count++;
    }

    /** Backward-shift deletion: no tombstones, so probe runs stay short however many changes. */
    private void delete(int hole) {
        int cap = words.capacity();
        int j = hole;
        while (true) {
            j = j + 1 == cap ? 0 : j + 1;
            long w = words.get(j);
            if (w == 0) {
                break;
            }
            int home = FactKey.home((int) (w >>> 32), cap);
            if (!FactKey.staysPast(hole, home, j)) {
                words.set(hole, w);
                hole = j;
            }
        }
        words.set(hole, 0);
        count--;
    }

    private void grow() {
        LongPages old = words;
        int oldCap = old.capacity();
        words = new LongPages(oldCap + (oldCap >> 1));
        count = 0;
        for (int s = 0; s < oldCap; s++) {
            long w = old.get(s);
            if (w != 0) {
                insert((int) (w >>> 32), (int) w);
            }
        }
    }

    private int newBucket() {
        int b;
        if (freeBucketCount > 0) {
            b = freeBuckets[--freeBucketCount];
        } else {
            if (bucketCount == buckets.length) {
                buckets = Arrays.copyOf(buckets, bucketCount * 2);
            }
            b = bucketCount++;
        }
        buckets[b] = new Bucket(token);
        return b;
    }
}
