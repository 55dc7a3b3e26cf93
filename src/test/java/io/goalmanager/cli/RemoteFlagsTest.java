package io.goalmanager.cli;

import org.junit.jupiter.api.Test;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;

import static org.assertj.core.api.Assertions.assertThat;

/** {@code -grpcport} and the flags that go with it, on the real command line (in this process). */
class RemoteFlagsTest {
    private record Run(int code, String out, String err) {
    }

    private static Run run(String... args) {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        ByteArrayOutputStream err = new ByteArrayOutputStream();
        int code = Main.run(args, new PrintStream(out, true, StandardCharsets.UTF_8),
                new PrintStream(err, true, StandardCharsets.UTF_8));
        return new Run(code, out.toString(StandardCharsets.UTF_8), err.toString(StandardCharsets.UTF_8));
    }

    @Test
    void grpcportServesAndSaysWhereAndThatTheTokenIsNeeded() {
        Run r = run("-once", "-grpcport", "0", "-token", "s3cret");
        assertThat(r.code()).as(r.err()).isZero();
        assertThat(r.err()).containsPattern("goal-manager: serving remote components \\(gRPC\\) on 127\\.0\\.0\\.1:\\d+"
                + " \\(bearer token required\\)");
        // the token counts for remote components: no "has no effect without -port"
        assertThat(r.err()).doesNotContain("-token has no effect");
    }

    @Test
    void theTlsFlagsGoTogetherAndNeedGrpcport() {
        Run half = run("-once", "-grpcport", "0", "-grpccert", "cert.pem");
        assertThat(half.code()).isEqualTo(2);
        assertThat(half.err()).contains("goal-manager: -grpccert and -grpckey go together");
        Run missing = run("-once", "-grpcport", "0", "-grpccert", "no-such-cert.pem", "-grpckey", "no-such-key.pem");
        assertThat(missing.code()).isEqualTo(2);
        assertThat(missing.err()).contains("goal-manager: cannot serve remote components").contains("no-such-cert.pem");
        Run alone = run("-once", "-grpchost", "0.0.0.0");
        assertThat(alone.code()).isZero();
        assertThat(alone.err()).contains("goal-manager: -grpchost has no effect without -grpcport");
        Run bad = run("-once", "-grpcport", "70000");
        assertThat(bad.code()).isEqualTo(2);
        assertThat(bad.err()).contains("-grpcport 70000: port must be 0..65535");
    }

    @Test
    void withoutATokenOtherHostsGetAWarning() {
        Run r = run("-once", "-grpcport", "0", "-grpchost", "0.0.0.0");
        assertThat(r.code()).as(r.err()).isZero();
        assertThat(r.err()).contains("goal-manager: warning: remote components can attach to 0.0.0.0:")
                .contains("without a token");
    }
}
