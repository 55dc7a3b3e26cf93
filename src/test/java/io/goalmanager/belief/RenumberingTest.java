package io.goalmanager.belief;

import org.junit.jupiter.api.Test;

import java.util.Random;

import static org.assertj.core.api.Assertions.assertThat;

/** The order compaction's renumbering against the plain array it replaces. */
class RenumberingTest {
    @Test
    void keptPositionsAreNumberedInOrderAndTheRestGo() {
        Random rnd = new Random(3);
        for (int span : new int[] {0, 1, 63, 64, 65, 1000, 100_003}) {
            Renumbering r = new Renumbering(span);
            int[] expected = new int[span];
            int next = 0;
            for (int p = 0; p < span; p++) {
                if (rnd.nextInt(3) == 0) {
                    r.keep(p);
                    expected[p] = next++;
                } else {
                    expected[p] = -1;
                }
            }
            r.done();
            assertThat(r.count()).isEqualTo(next);
            for (int p = 0; p < span; p++) {
                if (r.newPos(p) != expected[p] || r.isKept(p) != (expected[p] >= 0)) {
                    assertThat(r.newPos(p)).as("span %d position %d", span, p).isEqualTo(expected[p]);
                    assertThat(r.isKept(p)).as("span %d position %d kept", span, p).isEqualTo(expected[p] >= 0);
                }
            }
        }
    }
}
