package io.goalmanager.belief;

import org.junit.jupiter.api.Test;

import static org.assertj.core.api.Assertions.assertThat;

/** The paged order list: growth across pages, compaction, copies. */
class IdListTest {
    /** More than three pages of 65,536 entries. */
    private static final int MANY = 200_000;

    @Test
    void entriesSurviveGrowthAcrossPages() {
        IdList l = new IdList(4);
        for (int i = 0; i < MANY; i++) {
            assertThat(l.add(i * 7)).isEqualTo(i);
        }
        assertThat(l.span()).isEqualTo(MANY);
        assertThat(l.live()).isEqualTo(MANY);
        for (int i = 0; i < MANY; i++) {
            if (l.at(i) != i * 7) {
                assertThat(l.at(i)).as("entry %d", i).isEqualTo(i * 7);
            }
        }
    }

    @Test
    void removingTheLastEntryGivesItsPositionBack() {
        IdList l = new IdList(2);
        l.add(5);
        l.add(6);
        l.removed(true);
        assertThat(l.span()).isEqualTo(1);
        assertThat(l.add(7)).isEqualTo(1);
        l.removed(false);
        assertThat(l.span()).isEqualTo(2);
        assertThat(l.live()).isEqualTo(1);
    }

    @Test
    void staleOnlyWhenStaleEntriesOutnumberLiveOnes() {
        IdList l = new IdList(4);
        for (int i = 0; i < 10; i++) {
            l.add(i);
        }
        for (int i = 0; i < 5; i++) {
            l.removed(false);
        }
        assertThat(l.stale(1)).isFalse();
        l.removed(false);
        assertThat(l.stale(1)).isTrue();
    }

    @Test
    void compactionKeepsTheOrderAcrossPagesAndTheListGrowsAgain() {
        IdList l = new IdList(4);
        for (int i = 0; i < MANY; i++) {
            l.add(i);
        }
        Renumbering newPos = new Renumbering(MANY);
        int kept = 0;
        for (int p = 0; p < MANY; p += 3) {
            newPos.keep(p);
            kept++;
        }
        IdList before = new IdList(l);
        l.compactTo(newPos.done());
        assertThat(l.span()).isEqualTo(kept);
        assertThat(l.live()).isEqualTo(kept);
        for (int i = 0; i < kept; i++) {
            if (l.at(i) != i * 3) {
                assertThat(l.at(i)).as("entry %d", i).isEqualTo(i * 3);
            }
        }
        // shrunk to the pages it needs, then grown again: nothing of the old contents shows
        for (int i = 0; i < MANY; i++) {
            l.add(-i);
        }
        assertThat(l.span()).isEqualTo(kept + MANY);
        assertThat(l.at(kept)).isZero();
        assertThat(l.at(kept + MANY - 1)).isEqualTo(-(MANY - 1));
        assertThat(l.at(kept - 1)).isEqualTo((kept - 1) * 3);
        // the copy taken before is independent
        assertThat(before.span()).isEqualTo(MANY);
        assertThat(before.at(1)).isEqualTo(1);
        assertThat(before.at(MANY - 1)).isEqualTo(MANY - 1);
    }

    @Test
    void compactingASmallListShrinksItAndKeepsItUsable() {
        IdList l = new IdList(4);
        for (int i = 0; i < 100; i++) {
            l.add(i);
        }
        Renumbering newPos = new Renumbering(100);
        newPos.keep(10);
        newPos.keep(90);
        l.compactTo(newPos.done());
        assertThat(l.span()).isEqualTo(2);
        assertThat(l.at(0)).isEqualTo(10);
        assertThat(l.at(1)).isEqualTo(90);
        for (int i = 0; i < 50; i++) {
            l.add(1000 + i);
        }
        assertThat(l.at(51)).isEqualTo(1049);
    }
}
