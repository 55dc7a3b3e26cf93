package io.goalmanager.service;

import org.junit.jupiter.api.Test;

import java.util.Map;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

class QueryStringTest {
    @Test
    void splitsOnAmpersandsKeepsTheFirstOfARepeatedNameAndDecodesOnlyWhatIsEncoded() {
        assertThat(QueryString.parse("wait=30000").asMap()).isEqualTo(Map.of("wait", "30000"));
        assertThat(QueryString.parse("&wait=1&&limit=5&wait=2&flag&").asMap()).isEqualTo(Map.of("wait", "1", "limit", "5", "flag", ""));
        assertThat(QueryString.parse("status=ACTIVE%2CPENDING&q=a+b").asMap()).isEqualTo(Map.of("status", "ACTIVE,PENDING", "q", "a b"));
        assertThat(QueryString.parse("").asMap()).isEmpty();
        assertThat(QueryString.parse(null).asMap()).isEmpty();
    }

    @Test
    void aParameterIsFoundByItsWholeNameWithoutBuildingAMap() {
        QueryString q = QueryString.parse("waiting=5&wait=30000&wait=1&limit&x=");
        assertThat(q.get("wait")).isEqualTo("30000");
        assertThat(q.get("waiting")).isEqualTo("5");
        assertThat(q.get("wai")).isNull();
        assertThat(q.get("limit")).isEmpty();
        assertThat(q.get("x")).isEmpty();
        assertThat(q.get("status")).isNull();
        assertThat(QueryString.parse("status=ACTIVE%2CPENDING").get("status")).isEqualTo("ACTIVE,PENDING");
        assertThat(QueryString.parse(null).get("wait")).isNull();
    }

    @Test
    void aMalformedEscapeIsA400NamingThePart() {
        assertThatThrownBy(() -> QueryString.parse("wait=1&x=%zz"))
                .isInstanceOf(ApiError.class)
                .hasMessageContaining("malformed query parameter 'x=%zz'");
    }
}
