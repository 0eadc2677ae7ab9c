// Robocode's container, reduced to what the robot API asks of it outside a Robocode battle: the file streams
// that robocode.RobocodeFileOutputStream (and RobocodeFileWriter) open on a robot's data files, as Robocode's
// ThreadManager.createRobotFileStream opens them. Compiled by tests/conformance/compile_java.py, shipped as classes.
// Also the object stream that reads a team message with the receiving robot's classes (Robocode's
// net.sf.robocode.io.RobocodeObjectInputStream), which bots/java/host.py calls.
package tankarena;

import java.io.ByteArrayInputStream;
import java.io.FileOutputStream;
import java.io.IOException;
import java.io.ObjectInputStream;
import java.io.ObjectStreamClass;
import java.util.Collections;
import java.util.Map;
import java.util.WeakHashMap;

import net.sf.robocode.core.ContainerBase;
import net.sf.robocode.security.IThreadManagerBase;

public final class RobotFiles extends ContainerBase implements IThreadManagerBase {
    private static final Map<Thread, RobotFileSystem> SYSTEMS =
            Collections.synchronizedMap(new WeakHashMap<Thread, RobotFileSystem>());

    @Override
    protected <T> T getBaseComponent(Class<T> type) {
        return type.isInstance(this) ? type.cast(this) : null;
    }

    public boolean isSafeThread() {
        return true;
    }

    public FileOutputStream createRobotFileStream(String fileName, boolean append) throws IOException {
        RobotFileSystem files = SYSTEMS.get(Thread.currentThread());
        if (files == null) {
            throw new IOException("only a robot's own thread may write its data files, not "
                    + Thread.currentThread().getName());
        }
        return files.createRobotFileStream(fileName, append);
    }

    /** The robot running on {@code thread} writes its data files in {@code files}. */
    static void attach(Thread thread, RobotFileSystem files) {
        SYSTEMS.put(thread, files);
    }

    public static Object readMessage(byte[] data, final ClassLoader loader) throws IOException,
            ClassNotFoundException {
        try (ObjectInputStream in = new ObjectInputStream(new ByteArrayInputStream(data)) {
            @Override
            protected Class<?> resolveClass(ObjectStreamClass desc) throws IOException, ClassNotFoundException {
                try {
                    return Class.forName(desc.getName(), false, loader);
                } catch (ClassNotFoundException e) {
                    return super.resolveClass(desc);
                }
            }
        }) {
            return in.readObject();
        }
    }

    public static void install() {
        ContainerBase.instance = new RobotFiles();
    }
}
