package org.visitortracker.agents;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.core.json.JsonReadFeature;
import com.fasterxml.jackson.core.json.JsonWriteFeature;
import com.fasterxml.jackson.databind.DeserializationFeature;
import com.fasterxml.jackson.databind.JavaType;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.json.JsonMapper;
import jade.lang.acl.ACLMessage;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.ByteBuffer;
import java.nio.charset.StandardCharsets;

/**
 * The ACL edge: records to and from JSON message contents, and a binary envelope for messages that
 * carry pixels ({@code [int headerLength][header JSON][payload bytes]}), so a frame crosses containers
 * without base64 or Java serialization.
 */
public final class AclCodec {
    /** NaN and infinity are legal values here (no ground model, a point above the horizon). */
    public static final ObjectMapper JSON = JsonMapper.builder()
            .enable(JsonReadFeature.ALLOW_NON_NUMERIC_NUMBERS)
            .enable(JsonWriteFeature.WRITE_NAN_AS_STRINGS)
            .disable(DeserializationFeature.FAIL_ON_UNKNOWN_PROPERTIES)
            .build();

    private AclCodec() {}

    public static void writeJson(ACLMessage msg, Object content) {
        try {
            msg.setLanguage(Protocol.LANGUAGE);
            msg.setContent(JSON.writeValueAsString(content));
        } catch (JsonProcessingException e) {
            throw new IllegalArgumentException("cannot encode " + content.getClass().getSimpleName() + ": " + e.getMessage(), e);
        }
    }

    public static <T> T readJson(ACLMessage msg, Class<T> type) {
        try {
            return JSON.readValue(msg.getContent(), type);
        } catch (IOException e) {
            throw new IllegalArgumentException("bad " + msg.getOntology() + " content from "
                    + msg.getSender().getLocalName() + ": " + e.getMessage(), e);
        }
    }

    public static <T> T readJson(ACLMessage msg, JavaType type) {
        try {
            return JSON.readValue(msg.getContent(), type);
        } catch (IOException e) {
            throw new IllegalArgumentException("bad " + msg.getOntology() + " content from "
                    + msg.getSender().getLocalName() + ": " + e.getMessage(), e);
        }
    }

    /** A header object plus byte arrays (each length-prefixed; null arrays are written as length -1). */
    public static void writeEnvelope(ACLMessage msg, Object header, byte[]... payloads) {
        try {
            byte[] h = JSON.writeValueAsBytes(header);
            int size = 4 + h.length;
            for (byte[] p : payloads) size += 4 + (p == null ? 0 : p.length);
            ByteBuffer b = ByteBuffer.allocate(size);
            b.putInt(h.length).put(h);
            for (byte[] p : payloads) {
                b.putInt(p == null ? -1 : p.length);
                if (p != null) b.put(p);
            }
            msg.setLanguage("application/x-vt-envelope");
            msg.setByteSequenceContent(b.array());
        } catch (JsonProcessingException e) {
            throw new UncheckedIOException(e);
        }
    }

    public record Envelope<T>(T header, byte[][] payloads) {}

    public static <T> Envelope<T> readEnvelope(ACLMessage msg, Class<T> headerType, int payloadCount) {
        ByteBuffer b = ByteBuffer.wrap(msg.getByteSequenceContent());
        byte[] h = new byte[b.getInt()];
        b.get(h);
        byte[][] payloads = new byte[payloadCount][];
        for (int i = 0; i < payloadCount; i++) {
            int n = b.getInt();
            if (n >= 0) {
                payloads[i] = new byte[n];
                b.get(payloads[i]);
            }
        }
        try {
            return new Envelope<>(JSON.readValue(h, headerType), payloads);
        } catch (IOException e) {
            throw new IllegalArgumentException("bad " + msg.getOntology() + " envelope: " + e.getMessage(), e);
        }
    }

    static String utf8(byte[] b) {
        return new String(b, StandardCharsets.UTF_8);
    }
}
