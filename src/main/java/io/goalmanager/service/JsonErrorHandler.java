package io.goalmanager.service;

import com.fasterxml.jackson.databind.ObjectMapper;
import org.eclipse.jetty.http.HttpHeader;
import org.eclipse.jetty.http.HttpStatus;
import org.eclipse.jetty.server.Request;
import org.eclipse.jetty.server.Response;
import org.eclipse.jetty.server.handler.ErrorHandler;
import org.eclipse.jetty.util.Callback;

import java.nio.ByteBuffer;

/**
 * Answers the requests Jetty refuses before they reach the API (a malformed request line, headers
 * over the limit, a path that is not a valid URI) in the API's own shape: {@code {"error": "..."}}.
 */
final class JsonErrorHandler implements Request.Handler {
    private final ObjectMapper json;

    JsonErrorHandler(ObjectMapper json) {
        this.json = json;
    }

    @Override
    public boolean handle(Request request, Response response, Callback callback) {
        int status = response.getStatus();
        Object m = request.getAttribute(ErrorHandler.ERROR_MESSAGE);
        String reason = HttpStatus.getMessage(status);
        String message = m == null || m.toString().equalsIgnoreCase(reason) ? reason : reason + ": " + m;
        byte[] body = io.goalmanager.service.Request.errorBody(json, message);
        response.getHeaders().put(HttpHeader.CONTENT_TYPE, io.goalmanager.service.Request.JSON);
        response.getHeaders().put(HttpHeader.CACHE_CONTROL, "no-store");
        response.getHeaders().put(HttpHeader.CONTENT_LENGTH, body.length);
        response.write(true, ByteBuffer.wrap(body), callback);
        return true;
    }
}
