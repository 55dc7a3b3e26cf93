package io.goalmanager.belief;

import io.goalmanager.fol.Symbol;
import org.junit.jupiter.api.Test;

import java.util.ArrayList;
import java.util.List;

import static org.assertj.core.api.Assertions.assertThat;

/** An argument bucket's (position, id) entries: stale ones told by the fact's record, compaction, remapping. */
class BucketTest {
    /** A fact table of {@code n} unary facts {@code v0..}, fact {@code i} at order position {@code i}. */
    private static FactTable table(int n) {
        FactTable t = new FactTable();
        for (int i = 0; i < n; i++) {
            int id = t.add(new FactKey.Probe(List.of(new Symbol("v" + i))));
            t.setOrderPos(id, i);
        }
        return t;
    }

    private static List<Integer> ids(Bucket b) {
        List<Integer> out = new ArrayList<>();
        for (int i = 0; i < b.span(); i++) {
            out.add(b.id(i));
        }
        return out;
    }

    @Test
    void compactionDropsTheEntriesWhoseRecordMovedOrWentAway() {
        FactTable t = table(6);
        Bucket b = new Bucket(this);
        for (int id = 0; id < 6; id++) {
            b.add(id, id);
        }
        // fact 1 was re-asserted (a new position), fact 4 was retracted (its record freed)
        t.setOrderPos(1, 6);
        b.add(6, 1);
        b.removed(false);
        t.remove(new FactKey.Probe(List.of(new Symbol("v4"))));
        t.free(4);
        b.removed(false);
        assertThat(b.span()).isEqualTo(7);
        assertThat(b.live()).isEqualTo(5);
        b.compact(t);
        assertThat(ids(b)).containsExactly(0, 2, 3, 5, 1);
        assertThat(b.live()).isEqualTo(5);
        assertThat(b.pos(4)).isEqualTo(6);
    }

    @Test
    void staleWhenStaleEntriesOutnumberLiveOnesByTheFactor() {
        Bucket b = new Bucket(this);
        for (int i = 0; i < 9; i++) {
            b.add(i, i);
        }
        for (int i = 0; i < 6; i++) {
            b.removed(false);
        }
        assertThat(b.stale(2)).isFalse();
        b.removed(false);
        assertThat(b.stale(2)).isTrue();
    }

    @Test
    void remapRenumbersPositionsAndDropsTheGoneOnes() {
        Bucket b = new Bucket(this);
        for (int i = 0; i < 50_000; i++) {
            b.add(2 * i, i);
        }
        Bucket copy = new Bucket(b, this);
        Renumbering newPos = new Renumbering(100_000);
        for (int i = 0; i < 50_000; i += 2) {
            newPos.keep(2 * i);
        }
        b.remap(newPos.done());
        assertThat(b.span()).isEqualTo(25_000);
        for (int i = 0; i < 25_000; i++) {
            if (b.id(i) != 2 * i || b.pos(i) != i) {
                assertThat(new int[] {b.id(i), b.pos(i)}).as("entry %d", i).containsExactly(2 * i, i);
            }
        }
        // grown again past its pages after shrinking
        for (int i = 0; i < 40_000; i++) {
            b.add(25_000 + i, 7);
        }
        assertThat(b.span()).isEqualTo(65_000);
        assertThat(b.pos(64_999)).isEqualTo(64_999);
        assertThat(b.id(24_999)).isEqualTo(49_998);
        // the copy is untouched
        assertThat(copy.span()).isEqualTo(50_000);
        assertThat(copy.pos(49_999)).isEqualTo(99_998);
        assertThat(copy.id(49_999)).isEqualTo(49_999);
    }

    @Test
    void removingTheLastEntryDropsIt() {
        Bucket b = new Bucket(this);
        b.add(3, 1);
        b.add(4, 2);
        b.removed(true);
        assertThat(b.span()).isEqualTo(1);
        assertThat(b.live()).isEqualTo(1);
    }
}
