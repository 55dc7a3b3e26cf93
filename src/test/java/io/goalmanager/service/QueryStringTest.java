package io.goalmanager.service;

import org.junit.jupiter.api.Test;

import java.util.Map;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

class QueryStringTest {
    @Test
    void splitsOnAmpersandsKeepsTheFirstOfARepeatedNameAndDecodesOnlyWhatIsEncoded() {
        assertThat(QueryString.parse("wait=30000")).isEqualTo(Map.of("wait", "30000"));
        assertThat(QueryString.parse("&wait=1&&limit=5&wait=2&flag&")).isEqualTo(Map.of("wait", "1", "limit", "5", "flag", ""));
        assertThat(QueryString.parse("status=ACTIVE%2CPENDING&q=a+b")).isEqualTo(Map.of("status", "ACTIVE,PENDING", "q", "a b"));
        assertThat(QueryString.parse("")).isEmpty();
        assertThat(QueryString.parse(null)).isEmpty();
    }

    @Test
    void aMalformedEscapeIsA400NamingThePart() {
        assertThatThrownBy(() -> QueryString.parse("wait=1&x=%zz"))
                .isInstanceOf(ApiError.class)
                .hasMessageContaining("malformed query parameter 'x=%zz'");
    }
}
