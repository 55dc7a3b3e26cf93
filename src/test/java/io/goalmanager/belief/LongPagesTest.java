package io.goalmanager.belief;

import org.junit.jupiter.api.Test;

import static org.assertj.core.api.Assertions.assertThat;

/** The paged long array under the fact table, the argument indexes and the buckets. */
class LongPagesTest {
    private static final int PAGE = LongPages.PAGE;

    @Test
    void smallArraysAreOneExactPage() {
        LongPages a = new LongPages(10);
        assertThat(a.capacity()).isEqualTo(10);
        a.set(9, 42);
        a.grow(15);
        assertThat(a.capacity()).isEqualTo(15);
        assertThat(a.get(9)).isEqualTo(42);
        assertThat(a.get(14)).isZero();
        a.grow(12);
        assertThat(a.capacity()).as("growing to less is a no-op").isEqualTo(15);
    }

    @Test
    void growingPastAPageKeepsEveryEntryAndAddsWholePages() {
        LongPages a = new LongPages(100);
        for (int i = 0; i < 100; i++) {
            a.set(i, i * 3L);
        }
        a.grow(PAGE + 1);
        assertThat(a.capacity()).isEqualTo(2 * PAGE);
        a.grow(3 * PAGE + 5);
        assertThat(a.capacity()).isEqualTo(4 * PAGE);
        for (int i = 0; i < 100; i++) {
            assertThat(a.get(i)).isEqualTo(i * 3L);
        }
        for (int i = 100; i < a.capacity(); i++) {
            assertThat(a.get(i)).as("entry %d", i).isZero();
        }
        // entries on both sides of each page boundary are distinct cells
        for (int p = 1; p < 4; p++) {
            a.set(p * PAGE - 1, -p);
            a.set(p * PAGE, p);
        }
        for (int p = 1; p < 4; p++) {
            assertThat(a.get(p * PAGE - 1)).isEqualTo(-p);
            assertThat(a.get(p * PAGE)).isEqualTo(p);
            // a record read through page() sees the same cells
            assertThat(a.page(p * PAGE)[(p * PAGE) & LongPages.MASK]).isEqualTo(p);
            assertThat(a.page(p * PAGE - 1)[(p * PAGE - 1) & LongPages.MASK]).isEqualTo(-p);
        }
    }

    @Test
    void copiesAreIndependentAndACopyOfAPrefixIsSizedToIt() {
        LongPages a = new LongPages(2 * PAGE + 3);
        for (int i = 0; i < a.capacity(); i++) {
            a.set(i, i + 1L);
        }
        LongPages whole = new LongPages(a);
        LongPages prefix = new LongPages(a, PAGE + 2);
        LongPages small = new LongPages(a, 7);
        a.set(PAGE + 1, 0);
        a.set(3, 0);
        assertThat(whole.capacity()).isEqualTo(a.capacity());
        assertThat(whole.get(PAGE + 1)).isEqualTo(PAGE + 2L);
        assertThat(prefix.capacity()).isEqualTo(2 * PAGE);
        assertThat(prefix.get(PAGE + 1)).isEqualTo(PAGE + 2L);
        assertThat(prefix.get(PAGE + 2)).as("past the prefix").isZero();
        assertThat(small.capacity()).isEqualTo(7);
        assertThat(small.get(3)).isEqualTo(4L);
        assertThat(small.get(6)).isEqualTo(7L);
    }
}
