package io.goalmanager.testing;

import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.net.URI;
import java.net.URISyntaxException;
import java.net.URL;
import java.nio.charset.StandardCharsets;
import java.nio.file.FileSystem;
import java.nio.file.FileSystemAlreadyExistsException;
import java.nio.file.FileSystems;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collections;
import java.util.Enumeration;
import java.util.List;
import java.util.Map;
import java.util.stream.Stream;

/**
 * A script or Prolog text read from a file or a class path resource, named for messages: a file by
 * its absolute path (so that {@code FILE:LINE:COLUMN} messages point at it), a resource inside a
 * jar by its URL.
 *
 * @param name the name used in load messages and as the script's source
 * @param text the content
 * @param uri  where it came from ({@code file:} for files), for test sources in IDE reports
 */
record ScriptSource(String name, String text, URI uri) {
    /** The file, or every file ending in {@code suffix} under the folder, in name order. */
    static List<ScriptSource> fromPath(Path path, String suffix) {
        Path p = path.toAbsolutePath().normalize();
        if (!Files.exists(p)) {
            throw new IllegalArgumentException("no such file or folder: " + p);
        }
        List<ScriptSource> out = new ArrayList<>();
        try {
            if (Files.isDirectory(p)) {
                try (Stream<Path> files = Files.walk(p)) {
                    for (Path f : (Iterable<Path>) files.filter(f -> f.toString().endsWith(suffix))
                            .filter(Files::isRegularFile).sorted()::iterator) {
                        out.add(read(f, f.toString()));
                    }
                }
            } else {
                out.add(read(p, p.toString()));
            }
        } catch (IOException e) {
            throw new UncheckedIOException("cannot read " + p + ": " + e.getMessage(), e);
        }
        return out;
    }

    /**
     * A class path resource: a file, or a folder whose files ending in {@code suffix} are taken (in
     * every class path entry that has the folder, e.g. both {@code target/classes} and
     * {@code target/test-classes}).
     */
    static List<ScriptSource> fromResource(ClassLoader loader, String name, String suffix) {
        String res = name.startsWith("/") ? name.substring(1) : name;
        List<URL> urls;
        try {
            Enumeration<URL> found = loader.getResources(res);
            urls = Collections.list(found);
        } catch (IOException e) {
            throw new UncheckedIOException("cannot look up the resource " + res + ": " + e.getMessage(), e);
        }
        if (urls.isEmpty()) {
            throw new IllegalArgumentException("no class path resource " + res
                    + " (resources are looked up from the class path root: src/test/resources/" + res
                    + " is the resource " + res + ")");
        }
        List<ScriptSource> out = new ArrayList<>();
        for (URL url : urls) {
            List<ScriptSource> here = fromUrl(url, suffix);
            out.addAll(here);
            if (!isFolder(url) && !here.isEmpty()) {
                break; // a file: the first one on the class path, as the class loader would give it
            }
        }
        return out;
    }

    private static boolean isFolder(URL url) {
        if ("file".equals(url.getProtocol())) {
            try {
                return Files.isDirectory(Path.of(url.toURI()));
            } catch (URISyntaxException | IllegalArgumentException e) {
                return false;
            }
        }
        return url.getPath().endsWith("/");
    }

    private static List<ScriptSource> fromUrl(URL url, String suffix) {
        try {
            URI uri = url.toURI();
            if ("file".equals(uri.getScheme())) {
                List<ScriptSource> out = new ArrayList<>();
                for (ScriptSource s : fromPath(Path.of(uri), suffix)) {
                    Path src = sourceOf(Path.of(s.uri()));
                    out.add(new ScriptSource(src.toString(), s.text(), src.toUri()));
                }
                return out;
            }
            if ("jar".equals(uri.getScheme())) {
                return fromJar(uri, suffix);
            }
            try (InputStream in = url.openStream()) {
                return List.of(new ScriptSource(url.toString(), new String(in.readAllBytes(), StandardCharsets.UTF_8), uri));
            }
        } catch (URISyntaxException e) {
            throw new IllegalArgumentException("cannot read the resource " + url + ": " + e.getMessage(), e);
        } catch (IOException e) {
            throw new UncheckedIOException("cannot read the resource " + url + ": " + e.getMessage(), e);
        }
    }

    /**
     * The file that a Maven build copied to the class path, when it is still there: messages then name
     * {@code src/test/resources/x.asl}, which an IDE opens, rather than its copy under {@code target}.
     */
    static Path sourceOf(Path onClassPath) {
        String s = onClassPath.toString().replace('\\', '/');
        for (String[] pair : new String[][] {{"/target/test-classes/", "/src/test/resources/"},
                {"/target/classes/", "/src/main/resources/"}}) {
            int i = s.lastIndexOf(pair[0]);
            if (i >= 0) {
                Path src = Path.of(s.substring(0, i) + pair[1] + s.substring(i + pair[0].length()));
                if (Files.isRegularFile(src)) {
                    return src;
                }
            }
        }
        return onClassPath;
    }

    private static List<ScriptSource> fromJar(URI uri, String suffix) throws IOException {
        FileSystem fs;
        boolean opened = false;
        try {
            fs = FileSystems.newFileSystem(uri, Map.of());
            opened = true;
        } catch (FileSystemAlreadyExistsException e) {
            fs = FileSystems.getFileSystem(uri);
        }
        try {
            String spec = uri.getSchemeSpecificPart();
            Path inside = fs.getPath(spec.substring(spec.indexOf("!/") + 1));
            List<ScriptSource> out = new ArrayList<>();
            if (Files.isDirectory(inside)) {
                try (Stream<Path> files = Files.walk(inside)) {
                    for (Path f : (Iterable<Path>) files.filter(f -> f.toString().endsWith(suffix)).sorted()::iterator) {
                        out.add(read(f, f.toUri().toString()));
                    }
                }
            } else {
                out.add(read(inside, uri.toString()));
            }
            return out;
        } finally {
            if (opened) {
                fs.close();
            }
        }
    }

    private static ScriptSource read(Path file, String name) throws IOException {
        return new ScriptSource(name, Files.readString(file, StandardCharsets.UTF_8), file.toUri());
    }
}
