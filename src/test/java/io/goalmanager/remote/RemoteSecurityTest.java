package io.goalmanager.remote;

import io.goalmanager.GoalManagerImpl;
import io.goalmanager.goal.GoalStatus;
import io.goalmanager.testsupport.LogCapture;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.io.ByteArrayOutputStream;
import java.io.InputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.security.Key;
import java.security.KeyStore;
import java.security.cert.Certificate;
import java.util.Base64;
import java.util.concurrent.TimeUnit;

import static org.assertj.core.api.Assertions.assertThat;

/**
 * The token ({@code -token}, sent as call metadata) and TLS ({@code -grpccert}/{@code -grpckey}),
 * with a self-signed certificate made for the test by the JDK's keytool. The components run in
 * the test's process: what is tested is the transport, not the process boundary.
 */
class RemoteSecurityTest {
    @TempDir
    Path dir;

    private static RemoteRobot robot() {
        return new RemoteRobot(new PrintStream(new ByteArrayOutputStream(), true, StandardCharsets.UTF_8));
    }

    @Test
    void withATokenOnlyComponentsThatSendItAttach() throws Exception {
        RemoteConfig config = RemoteConfig.builder().port(0).token("s3cret").build();
        try (GoalManagerImpl gm = GoalManagerImpl.builder().grpc(config).build()) {
            String target = "localhost:" + gm.getRemoteServer().getPort();
            try (LogCapture log = LogCapture.of(RemoteComponent.class);
                 RemoteComponent none = RemoteComponent.attach(target, robot());
                 RemoteComponent wrong = RemoteComponent.builder(target, robot()).name("wrong").token("guess").attach()) {
                assertThat(none.awaitStopped(20, TimeUnit.SECONDS)).isTrue();
                assertThat(none.getRefusal()).startsWith("UNAUTHENTICATED: this Goal Manager needs a token");
                assertThat(wrong.awaitStopped(20, TimeUnit.SECONDS)).isTrue();
                assertThat(wrong.getRefusal()).isEqualTo("UNAUTHENTICATED: wrong bearer token");
                assertThat(gm.getActionDatabase().hasName("pickUp")).isFalse();
                // the component's side says why it gave up, once per component
                assertThat(log.awaitMessages(2, 5_000)).hasSize(2)
                        .allMatch(l -> l.startsWith("ERROR component ") && l.contains(" refused it: UNAUTHENTICATED: "))
                        .anyMatch(l -> l.endsWith("wrong bearer token; giving up"));
            }
            try (RemoteComponent right = RemoteComponent.builder(target, robot()).token("s3cret").attach()) {
                assertThat(right.awaitAttached(20, TimeUnit.SECONDS)).isTrue();
                assertThat(gm.joinOnGoal(gm.submitGoal("twice(self,4)"), 10_000)).isEqualTo(GoalStatus.SUCCEEDED);
            }
        }
    }

    @Test
    void withACertificateTheServerSpeaksTlsOnly() throws Exception {
        Path[] pem = selfSigned(dir);
        RemoteConfig config = RemoteConfig.builder().port(0).tls(pem[0], pem[1]).build();
        try (GoalManagerImpl gm = GoalManagerImpl.builder().grpc(config).build()) {
            String target = "localhost:" + gm.getRemoteServer().getPort();
            try (RemoteComponent tls = RemoteComponent.builder(target, robot()).tls(pem[0]).attach()) {
                assertThat(tls.awaitAttached(20, TimeUnit.SECONDS)).isTrue();
                long id = gm.submitGoal("greet(self,\"Bo\")");
                assertThat(gm.joinOnGoal(id, 10_000)).isEqualTo(GoalStatus.SUCCEEDED);
            }
            // plaintext, and TLS that does not trust the self-signed certificate: never attached
            try (RemoteComponent plain = RemoteComponent.builder(target, robot()).name("plain").attach();
                 RemoteComponent untrusting = RemoteComponent.builder(target, robot()).name("untrusting").tls().attach()) {
                assertThat(plain.awaitAttached(1500, TimeUnit.MILLISECONDS)).isFalse();
                assertThat(untrusting.awaitAttached(500, TimeUnit.MILLISECONDS)).isFalse();
                assertThat(gm.getRemoteServer().getComponents()).isEmpty();
            }
        }
    }

    @Test
    void aCertificateWithoutItsKeyIsRefused() {
        org.assertj.core.api.Assertions.assertThatThrownBy(() -> RemoteConfig.builder().tls(dir.resolve("c.pem"), null))
                .isInstanceOf(IllegalArgumentException.class).hasMessageContaining("both");
    }

    /** A self-signed certificate for localhost and 127.0.0.1: {cert.pem, key.pem (PKCS#8)}. */
    static Path[] selfSigned(Path dir) throws Exception {
        Path store = dir.resolve("gm.p12");
        String keytool = Path.of(System.getProperty("java.home"), "bin", "keytool").toString();
        Process p = new ProcessBuilder(keytool, "-genkeypair", "-alias", "gm", "-keyalg", "EC", "-groupname", "secp256r1",
                "-dname", "CN=localhost", "-ext", "SAN=dns:localhost,ip:127.0.0.1", "-validity", "2",
                "-keystore", store.toString(), "-storetype", "PKCS12", "-storepass", "changeit", "-keypass", "changeit")
                .redirectErrorStream(true).start();
        String log;
        try (InputStream in = p.getInputStream()) {
            log = new String(in.readAllBytes(), StandardCharsets.UTF_8);
        }
        assertThat(p.waitFor(60, TimeUnit.SECONDS)).isTrue();
        assertThat(p.exitValue()).as(log).isZero();
        KeyStore ks = KeyStore.getInstance("PKCS12");
        try (InputStream in = Files.newInputStream(store)) {
            ks.load(in, "changeit".toCharArray());
        }
        Key key = ks.getKey("gm", "changeit".toCharArray());
        Certificate cert = ks.getCertificate("gm");
        Path certPem = dir.resolve("cert.pem");
        Path keyPem = dir.resolve("key.pem");
        Files.writeString(certPem, pem("CERTIFICATE", cert.getEncoded()));
        Files.writeString(keyPem, pem("PRIVATE KEY", key.getEncoded())); // PKCS#8
        return new Path[] {certPem, keyPem};
    }

    private static String pem(String type, byte[] der) {
        return "-----BEGIN " + type + "-----\n" + Base64.getMimeEncoder(64, "\n".getBytes(StandardCharsets.US_ASCII))
                .encodeToString(der) + "\n-----END " + type + "-----\n";
    }
}
