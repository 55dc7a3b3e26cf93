package io.goalmanager.belief;

import java.util.Arrays;

/**
 * The facts of one functor by the value of one argument position, keyed by the value's hash: an
 * open-addressing table (linear probing) of {@code long} words, {@code hash << 32 | entry}, where
 * the entry is one fact id ({@code id + 1}) or a bucket of several ({@code -(bucket + 1)}).
 *
 * <p>Keys are hashes, not values: two values with the same hash share a bucket, which only adds
 * candidates that the caller's match rejects. So a lookup reads one word and never the value, and
 * most values (object names) name one fact and need no bucket at all.
 *
 * <p>A fact's position inside its bucket is kept by the caller ({@link FunctorIndex}'s per-fact
 * record), so removing it is one write.
 */
final class ArgIndex {
    private static final long LOW = 0xFFFFFFFFL;
    private long[] words;
    private int bits;
    private int count;
    private IdList[] buckets;
    private int[] freeBuckets;
    private int freeBucketCount;
    private int bucketCount;

    ArgIndex() {
        this.bits = 4;
        this.words = new long[1 << bits];
        this.buckets = new IdList[4];
        this.freeBuckets = new int[4];
    }

    ArgIndex(ArgIndex from) {
        this.bits = from.bits;
        this.words = from.words.clone();
        this.count = from.count;
        this.buckets = new IdList[from.buckets.length];
        for (int i = 0; i < from.bucketCount; i++) {
            IdList b = from.buckets[i];
            buckets[i] = b == null ? null : new IdList(b);
        }
        this.freeBuckets = from.freeBuckets.clone();
        this.freeBucketCount = from.freeBucketCount;
        this.bucketCount = from.bucketCount;
    }

    /** Files fact {@code id} under {@code key}, recording its bucket position in {@code rec[id * stride + offset]}. */
    void add(int key, int id, int[] rec, int stride, int offset) {
        int slot = find(key);
        if (slot < 0) {
            if ((count + 1) * 2 > words.length) {
                grow();
            }
            insert(key, id + 1);
            return;
        }
        int entry = (int) words[slot];
        if (entry > 0) {
            int first = entry - 1;
            int b = newBucket();
            IdList list = buckets[b];
            rec[first * stride + offset] = list.add(first);
            rec[id * stride + offset] = list.add(id);
            words[slot] = ((long) key << 32) | ((-(b + 1)) & LOW);
        } else {
            rec[id * stride + offset] = buckets[-entry - 1].add(id);
        }
    }

    /** Removes fact {@code id} from under {@code key}. */
    void remove(int key, int id, int[] rec, int stride, int offset) {
        int slot = find(key);
        if (slot < 0) {
            return;
        }
        int entry = (int) words[slot];
        if (entry > 0) {
            if (entry - 1 == id) {
                delete(slot);
            }
            return;
        }
        int b = -entry - 1;
        IdList list = buckets[b];
        list.remove(rec[id * stride + offset]);
        if (list.live() == 0) {
            buckets[b] = null;
            if (freeBucketCount == freeBuckets.length) {
                freeBuckets = Arrays.copyOf(freeBuckets, freeBucketCount * 2);
            }
            freeBuckets[freeBucketCount++] = b;
            delete(slot);
        } else if (list.sparse()) {
            list.compact(rec, stride, offset);
        }
    }

    /** The facts under {@code key}: -1 for none, an id ({@code >= 0}) for one, else {@code -(bucket + 2)}. */
    int lookup(int key) {
        int slot = find(key);
        if (slot < 0) {
            return -1;
        }
        // one id as id + 1 becomes id; bucket b as -(b + 1) becomes -(b + 2)
        return (int) words[slot] - 1;
    }

    /** The bucket that {@link #lookup} named by {@code -(bucket + 2)}. */
    IdList bucket(int looked) {
        return buckets[-looked - 2];
    }

    // ------------------------------------------------------------------ table

    private int find(int key) {
        int mask = words.length - 1;
        for (int i = FactKey.home(key, bits); ; i = (i + 1) & mask) {
            long w = words[i];
            if (w == 0) {
                return -1;
            }
            if ((int) (w >>> 32) == key) {
                return i;
            }
        }
    }

    private void insert(int key, int entry) {
        int mask = words.length - 1;
        int i = FactKey.home(key, bits);
        while (words[i] != 0) {
            i = (i + 1) & mask;
        }
        words[i] = ((long) key << 32) | (entry & LOW);
        count++;
    }

    /** Backward-shift deletion: no tombstones, so probe runs stay short however many changes. */
    private void delete(int hole) {
        int mask = words.length - 1;
        int j = hole;
        while (true) {
            j = (j + 1) & mask;
            long w = words[j];
            if (w == 0) {
                break;
            }
            int home = FactKey.home((int) (w >>> 32), bits);
            if (!FactKey.staysPast(hole, home, j)) {
                words[hole] = w;
                hole = j;
            }
        }
        words[hole] = 0;
        count--;
    }

    private void grow() {
        long[] old = words;
        bits++;
        words = new long[1 << bits];
        count = 0;
        for (long w : old) {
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
        buckets[b] = new IdList(4);
        return b;
    }
}
