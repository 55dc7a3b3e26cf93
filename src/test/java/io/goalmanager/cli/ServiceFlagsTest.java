package io.goalmanager.cli;

import io.goalmanager.Options;
import io.goalmanager.service.ServiceConfig;
import org.junit.jupiter.api.Test;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

/** The HTTP flags that guard the API: an empty -token, -allowhost and -alloworigin. */
class ServiceFlagsTest {

    private record Run(int code, String out, String err) {
    }

    private static Run run(String... args) {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        ByteArrayOutputStream err = new ByteArrayOutputStream();
        int code = Main.run(args, new PrintStream(out, true, StandardCharsets.UTF_8), new PrintStream(err, true, StandardCharsets.UTF_8));
        return new Run(code, out.toString(StandardCharsets.UTF_8), err.toString(StandardCharsets.UTF_8));
    }

    private static String script() throws Exception {
        return Path.of(ServiceFlagsTest.class.getResource("/asl/service/service.asl").toURI()).toString();
    }

    @Test
    void anEmptyTokenIsAUsageErrorNotAnOpenApi() throws Exception {
        for (String empty : new String[] {"", "   ", "\t"}) {
            Run r = run("-once", "-dbfile", script(), "-port", "0", "-token", empty, "-goal", "quick()");
            assertThat(r.code()).as("-token '%s'", empty).isEqualTo(2);
            assertThat(r.err()).contains("goal-manager: -token needs a secret").doesNotContain("serving the HTTP API");
            assertThat(r.out()).as("no goal ran").doesNotContain("GOAL 1");
        }
        // = form too, and also without -port: the flag is wrong wherever it is
        assertThat(run("-token=", "-once", "-dbfile", script()).code()).isEqualTo(2);
    }

    @Test
    void theBuilderRefusesAnEmptyTokenToo() {
        assertThatThrownBy(() -> ServiceConfig.builder().token("")).isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("empty");
        assertThatThrownBy(() -> ServiceConfig.builder().token(" ")).isInstanceOf(IllegalArgumentException.class);
        assertThat(ServiceConfig.builder().token(null).build().token()).isNull();
    }

    @Test
    void malformedAllowListsAreUsageErrors() throws Exception {
        Run host = run("-once", "-dbfile", script(), "-port", "0", "-allowhost", "http://robot1/", "-goal", "quick()");
        assertThat(host.code()).isEqualTo(2);
        assertThat(host.err()).contains("-allowhost 'http://robot1/' must be a host name");
        Run origin = run("-once", "-dbfile", script(), "-port", "0", "-alloworigin", "ui.local:3000", "-goal", "quick()");
        assertThat(origin.code()).isEqualTo(2);
        assertThat(origin.err()).contains("-alloworigin 'ui.local:3000' must be SCHEME://HOST[:PORT]");
    }

    @Test
    void allowListsAreTakenAndSaidToDoNothingWithoutPort() throws Exception {
        Options o = Options.parse("-allowhost", "robot1.local", "-allowhost", "proxy:8443", "-alloworigin", "http://ui.local:3000");
        assertThat(o.allowHosts()).containsExactly("robot1.local", "proxy:8443");
        assertThat(o.allowOrigins()).containsExactly("http://ui.local:3000");
        Run r = run("-once", "-dbfile", script(), "-allowhost", "robot1.local", "-goal", "quick()");
        assertThat(r.code()).isZero();
        assertThat(r.err()).contains("-allowhost has no effect without -port");
    }
}
