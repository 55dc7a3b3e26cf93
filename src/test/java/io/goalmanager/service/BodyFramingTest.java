package io.goalmanager.service;

import org.junit.jupiter.api.Test;

import static org.assertj.core.api.Assertions.assertThat;

class BodyFramingTest {
    @Test
    void aDeclaredLengthIsReadAsSent() {
        BodyFraming f = new BodyFraming(" 20 ", false, false);
        assertThat(f.present()).isTrue();
        assertThat(f.declared()).isEqualTo(20);
        assertThat(f.atMost(20)).isTrue();
        assertThat(f.atMost(19)).isFalse();
        assertThat(f.malformed()).isFalse();
    }

    @Test
    void noBodyAZeroLengthAndAChunkedBody() {
        BodyFraming none = new BodyFraming(null, false, false);
        assertThat(none.present()).isFalse();
        assertThat(none.atMost(0)).isTrue();
        assertThat(none.declared()).isEqualTo(-1);
        assertThat(new BodyFraming("0", false, false).present()).isFalse();
        BodyFraming chunked = new BodyFraming(null, true, false);
        assertThat(chunked.present()).isTrue();
        assertThat(chunked.atMost(Integer.MAX_VALUE)).as("size unknown").isFalse();
        assertThat(chunked.declared()).isEqualTo(-1);
        assertThat(chunked.malformed()).isFalse();
    }

    @Test
    void aLengthThatIsNotOneIsMalformed() {
        for (String bad : new String[] {"ten", "-5", "1e3", ""}) {
            BodyFraming f = new BodyFraming(bad, false, false);
            assertThat(f.malformed()).as(bad).isTrue();
            assertThat(f.declared()).as(bad).isEqualTo(-1);
            assertThat(f.atMost(1 << 20)).as(bad).isFalse();
        }
    }
}
