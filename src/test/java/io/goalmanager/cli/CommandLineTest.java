package io.goalmanager.cli;

import io.goalmanager.Options;
import org.junit.jupiter.api.Test;
import picocli.CommandLine;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.lang.reflect.Field;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

/** Usage errors, the help text, and the meaning of the belief flags in one process. */
class CommandLineTest {

    /** Output of one {@link Main#run} call. */
    private record Run(int code, String out, String err) {
    }

    private static Run run(String... args) {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        ByteArrayOutputStream err = new ByteArrayOutputStream();
        int code = Main.run(args, new PrintStream(out, true, StandardCharsets.UTF_8), new PrintStream(err, true, StandardCharsets.UTF_8));
        return new Run(code, out.toString(StandardCharsets.UTF_8), err.toString(StandardCharsets.UTF_8));
    }

    private static String script() throws Exception {
        return Path.of(CommandLineTest.class.getResource("/asl/service/service.asl").toURI()).toString();
    }

    @Test
    void aMistypedFlagIsNamedWithTheFlagItProbablyMeant() {
        Run r = run("-dbfil", "x.asl");
        assertThat(r.code()).isEqualTo(2);
        assertThat(r.err()).contains("goal-manager: unknown flag -dbfil, did you mean -dbfile?");
    }

    @Test
    void aFlagWithoutItsValueIsAUsageError() {
        Run r = run("-port");
        assertThat(r.code()).isEqualTo(2);
        assertThat(r.err()).contains("-port");
    }

    @Test
    void helpListsEveryFlag() throws Exception {
        Run r = run("-help");
        assertThat(r.code()).isZero();
        for (Field f : Options.class.getDeclaredFields()) {
            CommandLine.Option o = f.getAnnotation(CommandLine.Option.class);
            if (o != null) {
                assertThat(r.out()).as(f.getName()).contains(o.names()[0]);
            }
        }
        assertThat(r.out()).contains("-agentname", "-badaction", "-badstate", "-belief", "-beliefargs", "-beliefcomponent",
                "-dbfile", "-selector", "-editor", "-goal", "-beliefinit", "-component", "-once", "-check", "-port",
                "-host", "-token", "-allowscripts");
    }

    @Test
    void beliefArgsNameFilesToLoad() {
        Options o = Options.parse("-beliefargs", "-k a.pl -init b.pl");
        assertThat(o.beliefArgFiles()).containsExactly(Path.of("a.pl"), Path.of("b.pl"));
        Options quoted = Options.parse("-beliefargs=-k c.pl");
        assertThat(quoted.beliefArgFiles()).containsExactly(Path.of("c.pl"));
    }

    @Test
    void beliefArgsSetTheBoundsOfItsPrologQueries() {
        Options o = Options.parse("-beliefargs", "-k a.pl -timeout 500 -inferences 1000000 -solutions 50 -engines 2");
        assertThat(o.beliefArgFiles()).containsExactly(Path.of("a.pl"));
        assertThat(o.beliefLimits()).isEqualTo(io.goalmanager.belief.PrologLimits.DEFAULT.withTimeoutMillis(500)
                .withMaxInferences(1_000_000).withMaxSolutions(50).withEngines(2));
        assertThat(Options.parse().beliefLimits()).isEqualTo(io.goalmanager.belief.PrologLimits.DEFAULT);
        assertThatThrownBy(() -> Options.parse("-beliefargs", "-timeout 0").beliefLimits())
                .isInstanceOf(Options.UsageException.class).hasMessageContaining("-timeout needs a positive whole number, got '0'");
        assertThatThrownBy(() -> Options.parse("-beliefargs", "-engines").beliefLimits())
                .isInstanceOf(Options.UsageException.class).hasMessageContaining("-engines needs a positive whole number");
    }

    @Test
    void beliefArgsTheEmbeddedBeliefDoesNotKnowAreUsageErrors() {
        assertThatThrownBy(() -> Options.parse("-beliefargs", "-history 5").beliefArgFiles())
                .isInstanceOf(Options.UsageException.class).hasMessageContaining("unknown belief argument -history");
        assertThatThrownBy(() -> Options.parse("-beliefargs", "-k").beliefArgFiles())
                .isInstanceOf(Options.UsageException.class).hasMessageContaining("needs a file name");
        Run r = run("-once", "-beliefargs", "-history 5");
        assertThat(r.code()).isEqualTo(2);
        assertThat(r.err()).contains("unknown belief argument -history");
    }

    @Test
    void retentionFlagsSetTheGoalLayersBoundsAndRefuseWhatCannotBeOne() {
        try (var gm = Options.parse("-simretention", "0", "-goalretention", "10").toBuilder().build()) {
            assertThat(gm.getBasicGoalManager().getSimulatedStateRetention()).isZero();
        }
        try (var gm = Options.parse().toBuilder().build()) {
            assertThat(gm.getBasicGoalManager().getSimulatedStateRetention()).isEqualTo(1_000);
        }
        assertThatThrownBy(() -> Options.parse("-simretention", "-1").toBuilder())
                .isInstanceOf(Options.UsageException.class)
                .hasMessage("-simretention cannot be negative: -1 (0 keeps no simulated state after its goal ends)");
        assertThatThrownBy(() -> Options.parse("-goalretention", "0").toBuilder())
                .isInstanceOf(Options.UsageException.class).hasMessage("-goalretention must be at least 1: 0");
        Run r = run("-once", "-simretention", "-3");
        assertThat(r.code()).isEqualTo(2);
        assertThat(r.err()).contains("goal-manager: -simretention cannot be negative: -3");
        Run words = run("-once", "-simretention", "many");
        assertThat(words.code()).isEqualTo(2);
        assertThat(words.err()).contains("-simretention").contains("many");
    }

    @Test
    void beliefComponentIsAcceptedWithAWarning() throws Exception {
        Run r = run("-once", "-dbfile", script(), "-beliefcomponent", "MyBelief", "-goal", "quick()");
        assertThat(r.code()).isZero();
        assertThat(r.err()).contains("-beliefcomponent MyBelief").contains("ignored");
        assertThat(r.out()).contains("GOAL 1 SUCCEEDED SUCCESS quick()");
    }

    @Test
    void httpFlagsWithoutPortAreSaidToDoNothing() throws Exception {
        Run r = run("-once", "-dbfile", script(), "-token", "t", "-allowscripts", "-goal", "quick()");
        assertThat(r.code()).isZero();
        assertThat(r.err()).contains("-token has no effect without -port").contains("-allowscripts has no effect without -port");
    }

    @Test
    void onceWithPortServesWhileTheGoalsRunAndStopsAfter() throws Exception {
        Run r = run("-once", "-dbfile", script(), "-port", "0", "-goal", "sleepy(50)", "-goal", "broken()");
        assertThat(r.code()).isEqualTo(1);
        assertThat(r.err()).contains("serving the HTTP API on http://127.0.0.1:");
        assertThat(r.out()).contains("GOAL 1 SUCCEEDED SUCCESS sleepy(50)", "GOAL 2 FAILED FAIL broken() broken(arm)");
    }

    @Test
    void aPortThatCannotBeBoundIsExitCode2() throws Exception {
        try (java.net.ServerSocket taken = new java.net.ServerSocket(0, 1, java.net.InetAddress.getLoopbackAddress())) {
            Run r = run("-once", "-dbfile", script(), "-port", String.valueOf(taken.getLocalPort()), "-goal", "quick()");
            assertThat(r.code()).isEqualTo(2);
            assertThat(r.err()).contains("cannot serve on 127.0.0.1:" + taken.getLocalPort());
        }
    }
}
