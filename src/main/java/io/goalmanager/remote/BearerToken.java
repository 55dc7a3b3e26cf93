package io.goalmanager.remote;

import io.grpc.CallCredentials;
import io.grpc.Metadata;
import io.grpc.ServerCall;
import io.grpc.ServerCallHandler;
import io.grpc.ServerInterceptor;
import io.grpc.Status;

import java.nio.charset.StandardCharsets;
import java.security.MessageDigest;
import java.util.concurrent.Executor;

/**
 * The bearer token in the call metadata ({@code authorization: Bearer TOKEN}), the same token the
 * HTTP API asks for: checked by the Goal Manager, sent by the component.
 */
final class BearerToken {
    static final Metadata.Key<String> AUTHORIZATION = Metadata.Key.of("authorization", Metadata.ASCII_STRING_MARSHALLER);
    private static final String PREFIX = "Bearer ";

    private BearerToken() {
    }

    /** Refuses calls without the token (UNAUTHENTICATED) before any message is read. */
    static ServerInterceptor check(String token) {
        byte[] expected = (PREFIX + token).getBytes(StandardCharsets.UTF_8);
        return new ServerInterceptor() {
            @Override
            public <Q, A> ServerCall.Listener<Q> interceptCall(ServerCall<Q, A> call, Metadata headers,
                                                              ServerCallHandler<Q, A> next) {
                String given = headers.get(AUTHORIZATION);
                // compared in constant time: the answer's timing must not reveal the token
                if (given == null || !MessageDigest.isEqual(expected, given.getBytes(StandardCharsets.UTF_8))) {
                    call.close(Status.UNAUTHENTICATED.withDescription(given == null
                            ? "this Goal Manager needs a token: send the metadata 'authorization: Bearer TOKEN'"
                            : "wrong bearer token"), new Metadata());
                    return new ServerCall.Listener<>() {
                    };
                }
                return next.startCall(call, headers);
            }
        };
    }

    /** Sends the token with every call. */
    static CallCredentials send(String token) {
        String value = PREFIX + token;
        return new CallCredentials() {
            @Override
            public void applyRequestMetadata(RequestInfo info, Executor executor, MetadataApplier applier) {
                Metadata m = new Metadata();
                m.put(AUTHORIZATION, value);
                applier.apply(m);
            }
        };
    }
}
