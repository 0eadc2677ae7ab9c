// Robocode's container, reduced to what the robot API asks of it outside a Robocode battle: the file streams
// that robocode.RobocodeFileOutputStream opens on a robot's data files (robots write them with it, as in
// Robocode). Compiled once by tankarena (bots/java/jvm.py) with the JDK's compiler, against robocode.jar.
// Also the object stream that reads a team message with the receiving robot's classes (Robocode's
// net.sf.robocode.io.RobocodeObjectInputStream), which bots/java/host.py calls.
package tankarena;

import java.io.ByteArrayInputStream;
import java.io.File;
import java.io.FileOutputStream;
import java.io.IOException;
import java.io.ObjectInputStream;
import java.io.ObjectStreamClass;

import net.sf.robocode.core.ContainerBase;
import net.sf.robocode.security.IThreadManagerBase;

public final class RobotFiles extends ContainerBase implements IThreadManagerBase {
    @Override
    protected <T> T getBaseComponent(Class<T> type) {
        return type.isInstance(this) ? type.cast(this) : null;
    }

    public boolean isSafeThread() {
        return true;
    }

    public FileOutputStream createRobotFileStream(String fileName, boolean append) throws IOException {
        File file = new File(fileName);
        if (!file.isAbsolute()) {
            throw new IOException("a robot's data file is given by getDataFile(name), not as " + fileName);
        }
        return new FileOutputStream(file, append);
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
