// Times one build of Weka's J48 or REPTree (default options) on an ARFF whose last attribute
// is the class, in a fresh JVM as Weka's command line does: wall time and the CPU time of the
// building thread (JIT and GC threads excluded), then writes the printed tree to a file as
// Weka's command line prints it.
// Usage: java -cp weka.jar:DIR WekaBuildTime FILE.arff j48|reptree OUT.txt
import java.io.BufferedReader;
import java.io.FileReader;
import java.io.FileWriter;
import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;
import weka.classifiers.Classifier;
import weka.classifiers.trees.J48;
import weka.classifiers.trees.REPTree;
import weka.core.Instances;

public class WekaBuildTime {
  public static void main(String[] args) throws Exception {
    Instances data = new Instances(new BufferedReader(new FileReader(args[0])));
    data.setClassIndex(data.numAttributes() - 1);
    Classifier classifier = args[1].equals("j48") ? new J48() : new REPTree();
    ThreadMXBean threads = ManagementFactory.getThreadMXBean();
    long cpu = threads.getCurrentThreadCpuTime();
    long wall = System.nanoTime();
    classifier.buildClassifier(data);
    wall = System.nanoTime() - wall;
    cpu = threads.getCurrentThreadCpuTime() - cpu;
    System.out.printf("%s wall %.3f cpu %.3f%n", args[1], wall * 1e-9, cpu * 1e-9);
    FileWriter out = new FileWriter(args[2]);
    out.write(classifier.toString() + "\n");  // as the command line prints it (println)
    out.close();
  }
}
