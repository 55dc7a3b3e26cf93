package io.goalmanager.bench;

import java.io.BufferedInputStream;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.net.InetSocketAddress;
import java.net.Socket;
import java.nio.charset.StandardCharsets;

/**
 * A minimal HTTP/1.1 client for the benchmark: one kept-alive connection, one request at a time,
 * {@code Content-Length} answers only (what the service sends outside the event stream). It costs a
 * fraction of {@code java.net.http.HttpClient}, which matters when clients and server share the cores.
 */
final class BenchHttp implements AutoCloseable {
    /** Status and body of an answer. */
    record Answer(int status, byte[] body) {
        String text() {
            return new String(body, StandardCharsets.UTF_8);
        }
    }

    private final Socket socket;
    private final OutputStream out;
    private final InputStream in;
    private final ByteArrayOutputStream request = new ByteArrayOutputStream(256);
    private final StringBuilder line = new StringBuilder(128);
    private final String hostHeader;

    BenchHttp(String host, int port) throws IOException {
        hostHeader = host + ":" + port; // the service answers only to its own names
        socket = new Socket();
        socket.setTcpNoDelay(true);
        socket.connect(new InetSocketAddress(host, port), 5_000);
        socket.setSoTimeout(30_000);
        out = socket.getOutputStream();
        in = new BufferedInputStream(socket.getInputStream(), 16 * 1024);
    }

    Answer get(String path) throws IOException {
        return send("GET", path, null);
    }

    Answer post(String path, byte[] body) throws IOException {
        return send("POST", path, body);
    }

    private Answer send(String method, String path, byte[] body) throws IOException {
        request.reset();
        String head = method + " " + path + " HTTP/1.1\r\nHost: " + hostHeader
                + (body == null ? "" : "\r\nContent-Type: application/json")
                + "\r\nContent-Length: " + (body == null ? 0 : body.length) + "\r\n\r\n";
        request.write(head.getBytes(StandardCharsets.US_ASCII));
        if (body != null) {
            request.write(body);
        }
        request.writeTo(out); // one write: headers and body in one segment
        out.flush();
        int status = -1;
        int length = -1;
        while (true) {
            String l = readLine();
            if (l.isEmpty()) {
                break;
            }
            if (status < 0) {
                status = Integer.parseInt(l.substring(9, 12));
            } else if (l.regionMatches(true, 0, "content-length:", 0, 15)) {
                length = Integer.parseInt(l.substring(15).trim());
            }
        }
        byte[] b = length <= 0 ? new byte[0] : in.readNBytes(length);
        if (b.length != Math.max(length, 0)) {
            throw new IOException("connection closed in the middle of an answer");
        }
        return new Answer(status, b);
    }

    private String readLine() throws IOException {
        line.setLength(0);
        while (true) {
            int c = in.read();
            if (c < 0) {
                throw new IOException("connection closed");
            }
            if (c == '\n') {
                int n = line.length();
                if (n > 0 && line.charAt(n - 1) == '\r') {
                    line.setLength(n - 1);
                }
                return line.toString();
            }
            line.append((char) c);
        }
    }

    @Override
    public void close() throws IOException {
        socket.close();
    }
}
