package io.goalmanager.service;

import org.junit.jupiter.api.Test;

import java.io.IOException;
import java.net.http.HttpRequest;
import java.net.http.HttpResponse;
import java.util.LinkedHashMap;
import java.util.Map;

import static io.goalmanager.service.ServiceFixture.json;
import static org.assertj.core.api.Assertions.assertThat;

/**
 * Requests only from where they should come: the {@code Host} must be the service's own (a page that
 * rebinds its DNS name to 127.0.0.1 names its own host), the {@code Origin} the service's own or an
 * allowed one (a page cannot send requests blind), and bodies are JSON (a page can send text/plain,
 * forms and multipart anywhere without asking).
 */
class RequestOriginTest {

    private static Map<String, String> headers(String... kv) {
        Map<String, String> m = new LinkedHashMap<>();
        for (int i = 0; i < kv.length; i += 2) {
            m.put(kv[i], kv[i + 1]);
        }
        return m;
    }

    private static RawHttp.Answer get(ServiceFixture f, String path, String... kv) throws IOException {
        return RawHttp.send(f.service.getAddress(), "GET", path, headers(kv), null);
    }

    private static RawHttp.Answer post(ServiceFixture f, String path, String body, String... kv) throws IOException {
        return RawHttp.send(f.service.getAddress(), "POST", path, headers(kv), body);
    }

    @Test
    void theServicesOwnNamesAreServedOnLoopback() throws IOException {
        try (ServiceFixture f = ServiceFixture.start()) {
            int port = f.service.getPort();
            for (String host : new String[] {"127.0.0.1:" + port, "localhost:" + port, "LocalHost:" + port, "[::1]:" + port,
                "localhost", "127.0.0.1", "localhost.:" + port}) {
                assertThat(get(f, "/goals", "Host", host).status()).as(host).isEqualTo(200);
            }
        }
    }

    @Test
    void aForeignHostIsRefusedBeforeAnythingRuns() throws IOException {
        try (ServiceFixture f = ServiceFixture.start()) {
            int port = f.service.getPort();
            for (String host : new String[] {"attacker.example:" + port, "127.0.0.1.attacker.example:" + port, "localhost.attacker.example",
                "10.1.2.3:" + port}) {
                RawHttp.Answer a = get(f, "/goals", "Host", host);
                assertThat(a.status()).as(host).isEqualTo(403);
                assertThat(a.header("Content-Type")).startsWith("application/json");
                assertThat(a.json().get("error").asText()).contains("requests for host '" + host + "' are refused")
                        .contains("127.0.0.1").contains("-allowhost");
            }
            // a page after DNS rebinding: its own name, the API's address; nothing it asks for happens
            RawHttp.Answer a = post(f, "/beliefs", "{\"assert\": \"door(open)\"}", "Host", "attacker.example:" + port,
                    "Content-Type", "application/json");
            assertThat(a.status()).isEqualTo(403);
            assertThat(f.gm.getStateMachine().holds("door(open)")).isFalse();
            assertThat(post(f, "/goals", "{\"goal\": \"quick()\"}", "Host", "attacker.example:" + port,
                    "Content-Type", "application/json").status()).isEqualTo(403);
            assertThat(f.gm.getGoals()).isEmpty();
        }
    }

    @Test
    void allowedHostsAreServedAndAPortInTheListIsChecked() throws IOException {
        try (ServiceFixture f = ServiceFixture.start(c -> c.allowHost("robot1.local").allowHost("proxy.local:8443"))) {
            int port = f.service.getPort();
            assertThat(get(f, "/goals", "Host", "robot1.local:" + port).status()).isEqualTo(200);
            assertThat(get(f, "/goals", "Host", "ROBOT1.local").status()).isEqualTo(200);
            assertThat(get(f, "/goals", "Host", "proxy.local:8443").status()).isEqualTo(200);
            assertThat(get(f, "/goals", "Host", "proxy.local:9999").status()).isEqualTo(403);
            assertThat(get(f, "/goals", "Host", "robot2.local:" + port).status()).isEqualTo(403);
        }
        try (ServiceFixture f = ServiceFixture.start(c -> c.allowHost("*"))) {
            assertThat(get(f, "/goals", "Host", "anything.example").status()).isEqualTo(200);
        }
    }

    @Test
    void aForeignOriginIsRefusedAndTheServicesOwnIsServed() throws IOException {
        try (ServiceFixture f = ServiceFixture.start()) {
            int port = f.service.getPort();
            String host = "127.0.0.1:" + port;
            RawHttp.Answer blind = post(f, "/goals", "{\"goal\": \"quick()\"}", "Host", host,
                    "Origin", "http://attacker.example", "Content-Type", "application/json");
            assertThat(blind.status()).isEqualTo(403);
            assertThat(blind.json().get("error").asText())
                    .isEqualTo("requests from web pages of http://attacker.example are refused"
                            + " (start the service with -alloworigin http://attacker.example to allow that origin)");
            assertThat(f.gm.getGoals()).as("nothing submitted").isEmpty();
            // GETs too: the answer would be read by a page after DNS rebinding
            assertThat(get(f, "/beliefs/facts", "Host", host, "Origin", "http://attacker.example").status()).isEqualTo(403);
            // pages without an origin (sandboxed frames, files) and other ports of the same host are other origins
            assertThat(get(f, "/goals", "Host", host, "Origin", "null").status()).isEqualTo(403);
            assertThat(get(f, "/goals", "Host", host, "Origin", "http://127.0.0.1:" + (port == 1 ? 2 : port - 1)).status())
                    .isEqualTo(403);
            assertThat(get(f, "/goals", "Host", host, "Origin", "https://127.0.0.1:" + port).status()).isEqualTo(403);
            // the service's own origin
            assertThat(get(f, "/goals", "Host", host, "Origin", "http://127.0.0.1:" + port).status()).isEqualTo(200);
            assertThat(get(f, "/goals", "Host", host, "Origin", "http://localhost:" + port).status()).isEqualTo(200);
            RawHttp.Answer own = get(f, "/goals", "Host", host, "Origin", "http://localhost:" + port);
            assertThat(own.header("Access-Control-Allow-Origin")).as("no CORS for the own origin").isNull();
        }
    }

    @Test
    void anAllowedOriginGetsCorsAnswersAndItsPreflightNeedsNoToken() throws IOException {
        String ui = "http://ui.local:3000";
        try (ServiceFixture f = ServiceFixture.start(c -> c.allowOrigin(ui).token("s3cret"))) {
            String host = "127.0.0.1:" + f.service.getPort();
            RawHttp.Answer pre = RawHttp.send(f.service.getAddress(), "OPTIONS", "/goals", headers("Host", host, "Origin", ui,
                    "Access-Control-Request-Method", "POST", "Access-Control-Request-Headers", "authorization, content-type"), null);
            assertThat(pre.status()).isEqualTo(204);
            assertThat(pre.header("Access-Control-Allow-Origin")).isEqualTo(ui);
            assertThat(pre.header("Access-Control-Allow-Methods")).contains("POST");
            assertThat(pre.header("Access-Control-Allow-Headers")).contains("Authorization").contains("Content-Type");
            RawHttp.Answer posted = post(f, "/goals", "{\"goal\": \"quick()\"}", "Host", host, "Origin", ui,
                    "Content-Type", "application/json", "Authorization", "Bearer s3cret");
            assertThat(posted.status()).isEqualTo(201);
            assertThat(posted.header("Access-Control-Allow-Origin")).isEqualTo(ui);
            assertThat(posted.header("Vary")).isEqualTo("Origin");
            // the token is still needed for everything but the preflight
            assertThat(get(f, "/goals", "Host", host, "Origin", ui).status()).isEqualTo(401);
            // another page's preflight is refused
            assertThat(RawHttp.send(f.service.getAddress(), "OPTIONS", "/goals", headers("Host", host,
                    "Origin", "http://attacker.example", "Access-Control-Request-Method", "POST"), null).status()).isEqualTo(403);
        }
    }

    @Test
    void postBodiesMustBeJson() throws IOException {
        try (ServiceFixture f = ServiceFixture.start(c -> c.allowScripts(true))) {
            String host = "127.0.0.1:" + f.service.getPort();
            String goal = "{\"goal\": \"quick()\"}";
            // what a web page can send anywhere without a preflight: text/plain, forms, multipart
            for (String type : new String[] {"text/plain", "text/plain;charset=UTF-8", "application/x-www-form-urlencoded",
                "multipart/form-data; boundary=x"}) {
                RawHttp.Answer a = post(f, "/goals", goal, "Host", host, "Content-Type", type);
                assertThat(a.status()).as(type).isEqualTo(415);
                assertThat(a.header("Content-Type")).startsWith("application/json");
                assertThat(a.json().get("error").asText()).as(type)
                        .contains("unsupported Content-Type").contains("/goals takes application/json");
            }
            RawHttp.Answer none = post(f, "/goals", goal, "Host", host);
            assertThat(none.status()).isEqualTo(415);
            assertThat(none.json().get("error").asText()).contains("no Content-Type: send it as application/json");
            assertThat(post(f, "/beliefs", "{\"assert\": \"door(open)\"}", "Host", host, "Content-Type", "text/plain").status())
                    .isEqualTo(415);
            assertThat(f.gm.getGoals()).as("nothing submitted").isEmpty();
            assertThat(f.gm.getStateMachine().holds("door(open)")).isFalse();
            // JSON with or without a charset; a bodiless control POST needs no type, a typed one must be JSON
            assertThat(post(f, "/goals", goal, "Host", host, "Content-Type", "application/json; charset=utf-8").status())
                    .isEqualTo(201);
            long id = f.submit("sleepy(5000)");
            assertThat(post(f, "/goals/" + id + "/suspend", "", "Host", host, "Content-Type", "text/plain").status())
                    .isEqualTo(415);
            assertThat(RawHttp.send(f.service.getAddress(), "POST", "/goals/" + id + "/cancel", headers("Host", host), null)
                    .status()).isEqualTo(200);
            // scripts are ASL text, sent as text/x-asl
            HttpResponse<String> asJson = f.post("/scripts", "() = hello() { !x = op:+(1, 1); }");
            assertThat(asJson.statusCode()).isEqualTo(415);
            assertThat(json(asJson).get("error").asText()).contains("/scripts takes ASL text as text/x-asl");
            assertThat(f.postAsl("/scripts", "() = hello() { !x = op:+(1, 1); }").statusCode()).isEqualTo(200);
            // the usual client, for once with the wrong type
            HttpResponse<String> plain = f.send(f.request("/goals").header("Content-Type", "text/plain")
                    .POST(HttpRequest.BodyPublishers.ofString(goal)));
            assertThat(plain.statusCode()).isEqualTo(415);
        }
    }

    /**
     * A request refused before its body was read (a body of the wrong type, a foreign host) has its
     * body read before the answer: a client that sends its body after its headers gets the answer and
     * keeps its connection. Answered at once, the connection would be closed on the unread body.
     */
    @Test
    void aRefusedRequestsLateBodyIsReadAndTheConnectionKept() throws Exception {
        try (ServiceFixture f = ServiceFixture.start(); RawHttp.Client c = new RawHttp.Client(f)) {
            String body = "{\"goal\": \"quick()\"}";
            String[][] refused = {
                {"POST /goals HTTP/1.1\r\nHost: " + c.host + "\r\nContent-Type: text/plain\r\n", "415"},
                {"POST /goals HTTP/1.1\r\nHost: attacker.example\r\nContent-Type: application/json\r\n", "403"},
                {"POST /nowhere HTTP/1.1\r\nHost: " + c.host + "\r\nContent-Type: application/json\r\n", "404"},
            };
            for (String[] r : refused) {
                c.send(r[0] + "Content-Length: " + body.length() + "\r\n\r\n");
                Thread.sleep(100); // the headers alone are read and refused
                c.send(body);
                RawHttp.Answer a = c.read();
                assertThat(a.status()).as(r[1]).isEqualTo(Integer.parseInt(r[1]));
                assertThat(a.header("Connection")).as(r[1]).isNull();
            }
            c.send(RawHttp.post("/goals", body, c.host));
            assertThat(c.read().status()).as("the same connection, still open").isEqualTo(201);
            assertThat(f.gm.getGoals()).as("only the last was submitted").hasSize(1);
        }
    }

    /** A client that sends its body only when asked ({@code Expect: 100-continue}) is not asked: the refusal comes at once. */
    @Test
    void aRefusedRequestThatExpectsToBeAskedForItsBodyIsAnsweredAtOnce() throws Exception {
        try (ServiceFixture f = ServiceFixture.start(); RawHttp.Client c = new RawHttp.Client(f)) {
            c.send("POST /goals HTTP/1.1\r\nHost: " + c.host + "\r\nContent-Type: text/plain\r\nContent-Length: 20\r\n"
                    + "Expect: 100-continue\r\n\r\n");
            assertThat(c.read().status()).isEqualTo(415);
        }
    }
}
