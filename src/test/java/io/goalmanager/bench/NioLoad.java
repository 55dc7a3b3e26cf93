package io.goalmanager.bench;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.net.InetSocketAddress;
import java.net.StandardSocketOptions;
import java.nio.ByteBuffer;
import java.nio.channels.SelectionKey;
import java.nio.channels.Selector;
import java.nio.channels.SocketChannel;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

/**
 * The benchmark's load generator: {@code connections} keep-alive HTTP/1.1 connections driven by one
 * thread through a selector (as wrk does), each with one request in flight, each acting as one client
 * of the goal API. One thread for all clients keeps the generator's share of the two cores small: no
 * thread per client to wake for every answer. Answers are read as they come ({@code Content-Length}
 * bodies only) and only the two fields a client needs ({@code "id"}, {@code "status"}) are scanned.
 * Requests are encoded once (a poll has its goal's digits written into a buffer of its connection) and
 * sockets are read and written through direct buffers (a heap buffer would go through the JDK's
 * temporary direct buffers: a thread-local lookup and a copy per call), so the generator allocates
 * nothing per request: its cost is the system calls, as a fair client's is.
 *
 * <p>A goal is counted when its client has seen it {@code SUCCEEDED}: with {@link Flow#TWO_REQUESTS}
 * after {@code POST /goals} and {@code GET /goals/{id}?wait=} (again while the answer says PENDING or
 * ACTIVE), with {@link Flow#ONE_REQUEST} after {@code POST /goals?wait=}. The latency is from the first
 * byte of the POST to the last byte of the answer that ends the goal.
 */
final class NioLoad {
    /** How a client reaches a goal's end. */
    enum Flow { TWO_REQUESTS, ONE_REQUEST }

    private static final byte[] BODY = "{\"goal\": \"step()\"}".getBytes(StandardCharsets.US_ASCII);
    private static final int MAX_LATENCIES = 1 << 20;
    private static final byte[] POLL_PREFIX = "GET /goals/".getBytes(StandardCharsets.US_ASCII);
    private static final byte[] HEADER_END = {'\r', '\n', '\r', '\n'};
    private static final byte[] CONTENT_LENGTH = "content-length:".getBytes(StandardCharsets.US_ASCII);
    private static final byte[] ID = "\"id\":".getBytes(StandardCharsets.US_ASCII);
    private static final byte[] STATUS = "\"status\":\"".getBytes(StandardCharsets.US_ASCII);
    private static final byte[] SUCCEEDED = "SUCCEEDED".getBytes(StandardCharsets.US_ASCII);

    private NioLoad() {
    }

    /**
     * Runs {@code connections} clients against {@code 127.0.0.1:port} for {@code seconds}; returns the
     * goals done, the time and every goal's latency (sorted).
     */
    static ServiceBench.Result run(int port, int connections, double seconds, Flow flow) throws IOException {
        String host = "127.0.0.1:" + port; // the service answers only to its own names
        byte[] post = post(flow == Flow.ONE_REQUEST ? "/goals?wait=10000" : "/goals", host, BODY);
        try (Selector selector = Selector.open()) {
            List<Conn> conns = new ArrayList<>();
            try {
                for (int i = 0; i < connections; i++) {
                    SocketChannel ch = SocketChannel.open();
                    ch.setOption(StandardSocketOptions.TCP_NODELAY, true);
                    ch.connect(new InetSocketAddress("127.0.0.1", port));
                    ch.configureBlocking(false);
                    Conn c = new Conn(ch, host, post, flow);
                    c.key = ch.register(selector, SelectionKey.OP_READ, c);
                    conns.add(c);
                }
                long start = System.nanoTime();
                long end = start + (long) (seconds * 1e9);
                for (Conn c : conns) {
                    c.startGoal(System.nanoTime());
                }
                long now = start;
                try {
                    while (now < end) {
                        // the ready keys handed over one by one: no selected-key set, no iterator per wake-up
                        selector.select(NioLoad::ready, Math.max(1, (end - now) / 1_000_000));
                        now = System.nanoTime();
                    }
                } catch (UncheckedIOException e) {
                    throw e.getCause();
                }
                double elapsed = (System.nanoTime() - start) / 1e9;
                long goals = 0;
                long errors = 0;
                int kept = 0;
                for (Conn c : conns) {
                    goals += c.done;
                    errors += c.errors;
                    kept += Math.min(c.done, c.latencies.length);
                }
                long[] all = new long[kept];
                int k = 0;
                for (Conn c : conns) {
                    int n = (int) Math.min(c.done, c.latencies.length);
                    System.arraycopy(c.latencies, 0, all, k, n);
                    k += n;
                }
                Arrays.sort(all);
                return new ServiceBench.Result(goals, elapsed, all, errors);
            } finally {
                for (Conn c : conns) {
                    c.ch.close();
                }
            }
        }
    }

    private static void ready(SelectionKey k) {
        Conn c = (Conn) k.attachment();
        try {
            if (k.isWritable()) {
                c.flush();
            }
            if (k.isReadable()) {
                c.readable(System.nanoTime());
            }
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /** A POST with a JSON body, encoded once per run. */
    private static byte[] post(String path, String host, byte[] body) {
        String head = "POST " + path + " HTTP/1.1\r\nHost: " + host
                + "\r\nContent-Type: application/json\r\nContent-Length: " + body.length + "\r\n\r\n";
        byte[] h = head.getBytes(StandardCharsets.US_ASCII);
        byte[] all = Arrays.copyOf(h, h.length + body.length);
        System.arraycopy(body, 0, all, h.length, body.length);
        return all;
    }

    /** One client: one connection, one request at a time. */
    private static final class Conn {
        final SocketChannel ch;
        final byte[] post;
        final Flow flow;
        // direct buffers: a heap buffer's every read and write goes through a temporary direct buffer
        // of the JDK's (a thread-local lookup and a copy); answers are copied once into inBytes to be scanned
        final ByteBuffer in = ByteBuffer.allocateDirect(64 * 1024);
        final byte[] inBytes = new byte[64 * 1024];
        final ByteBuffer postOut;
        final byte[] pollSuffix;
        final byte[] poll;
        final ByteBuffer pollOut;
        // grown as needed: a fixed 8 MB per client would be most of what the generator allocates
        long[] latencies = new long[4096];
        SelectionKey key;
        ByteBuffer out;
        long goalStart;
        boolean posted;
        long done;
        long errors;

        Conn(SocketChannel ch, String host, byte[] post, Flow flow) {
            this.ch = ch;
            this.post = post;
            this.flow = flow;
            this.postOut = ByteBuffer.allocateDirect(post.length).put(post).flip();
            this.pollSuffix = ("?wait=10000 HTTP/1.1\r\nHost: " + host + "\r\n\r\n").getBytes(StandardCharsets.US_ASCII);
            this.poll = new byte[POLL_PREFIX.length + 20 + pollSuffix.length];
            System.arraycopy(POLL_PREFIX, 0, poll, 0, POLL_PREFIX.length);
            this.pollOut = ByteBuffer.allocateDirect(poll.length);
        }

        void startGoal(long now) throws IOException {
            goalStart = now;
            posted = false;
            postOut.clear();
            out = postOut;
            flush();
        }

        /** {@code GET /goals/{id}?wait=}: the pre-encoded head with the id's digits written in; no allocation. */
        void sendPoll(long id) throws IOException {
            if (id < 0) {
                throw new IOException("an answer without a goal id");
            }
            byte[] b = poll;
            int i = POLL_PREFIX.length;
            int digits = 1;
            for (long v = id / 10; v > 0; v /= 10) {
                digits++;
            }
            for (int k = i + digits - 1; k >= i; k--) {
                b[k] = (byte) ('0' + id % 10);
                id /= 10;
            }
            i += digits;
            System.arraycopy(pollSuffix, 0, b, i, pollSuffix.length);
            pollOut.clear();
            pollOut.put(b, 0, i + pollSuffix.length).flip();
            out = pollOut;
            flush();
        }

        void flush() throws IOException {
            ch.write(out);
            // a request that did not fit waits for the socket; usually it is written at once
            key.interestOps(out.hasRemaining() ? SelectionKey.OP_READ | SelectionKey.OP_WRITE : SelectionKey.OP_READ);
        }

        void readable(long now) throws IOException {
            int from = in.position();
            if (ch.read(in) < 0) {
                throw new IOException("the server closed a connection");
            }
            // one request in flight: at most one answer in the buffer
            int limit = in.position();
            byte[] b = inBytes;
            in.get(from, b, from, limit - from);
            int headEnd = indexOf(b, 0, limit, HEADER_END);
            if (headEnd < 0) {
                return;
            }
            int bodyStart = headEnd + 4;
            int length = contentLength(b, bodyStart);
            if (limit < bodyStart + length) {
                return;
            }
            int status = (b[9] - '0') * 100 + (b[10] - '0') * 10 + (b[11] - '0');
            int bodyEnd = bodyStart + length;
            answer(now, status, b, bodyStart, bodyEnd);
            // keep what follows (nothing, with one request in flight; its answer cannot have come yet)
            if (bodyEnd == limit) {
                in.clear();
            } else {
                System.arraycopy(b, bodyEnd, b, 0, limit - bodyEnd);
                in.limit(limit).position(bodyEnd);
                in.compact();
            }
        }

        private void answer(long now, int status, byte[] b, int from, int to) throws IOException {
            if (status != 200 && status != 201) {
                errors++;
                startGoal(now);
                return;
            }
            if (flow == Flow.TWO_REQUESTS && !posted) {
                posted = true;
                sendPoll(number(b, from, to, ID));
                return;
            }
            int s = indexOf(b, from, to, STATUS);
            if (s < 0) {
                errors++;
                startGoal(now);
                return;
            }
            s += STATUS.length;
            if (startsWith(b, s, to, SUCCEEDED)) {
                if (done == latencies.length && done < MAX_LATENCIES) {
                    latencies = Arrays.copyOf(latencies, latencies.length * 2);
                }
                if (done < latencies.length) {
                    latencies[(int) done] = now - goalStart;
                }
                done++;
                startGoal(now);
            } else if (b[s] == 'P' || b[s] == 'A') {
                // PENDING or ACTIVE when the wait ran out: ask again
                sendPoll(number(b, from, to, ID));
            } else {
                errors++;
                startGoal(now);
            }
        }
    }

    private static int contentLength(byte[] b, int headEnd) {
        int i = 0;
        while (i < headEnd) {
            if ((b[i] | 0x20) == 'c' && regionMatchesLower(b, i, CONTENT_LENGTH)) {
                int j = i + CONTENT_LENGTH.length;
                while (b[j] == ' ') {
                    j++;
                }
                int n = 0;
                while (b[j] >= '0' && b[j] <= '9') {
                    n = n * 10 + (b[j++] - '0');
                }
                return n;
            }
            i++;
        }
        return 0;
    }

    private static boolean regionMatchesLower(byte[] b, int at, byte[] lower) {
        for (int k = 0; k < lower.length; k++) {
            byte c = b[at + k];
            if (c >= 'A' && c <= 'Z') {
                c = (byte) (c | 0x20);
            }
            if (c != lower[k]) {
                return false;
            }
        }
        return true;
    }

    private static long number(byte[] b, int from, int to, byte[] field) {
        int i = indexOf(b, from, to, field);
        if (i < 0) {
            return -1;
        }
        i += field.length;
        long n = 0;
        while (i < to && b[i] >= '0' && b[i] <= '9') {
            n = n * 10 + (b[i++] - '0');
        }
        return n;
    }

    private static boolean startsWith(byte[] b, int at, int to, byte[] p) {
        if (at + p.length > to) {
            return false;
        }
        for (int k = 0; k < p.length; k++) {
            if (b[at + k] != p[k]) {
                return false;
            }
        }
        return true;
    }

    private static int indexOf(byte[] b, int from, int to, byte[] p) {
        outer:
        for (int i = from; i <= to - p.length; i++) {
            for (int k = 0; k < p.length; k++) {
                if (b[i + k] != p[k]) {
                    continue outer;
                }
            }
            return i;
        }
        return -1;
    }
}
