/* The MPI calls of `mpirun -n N vbi study`, behind a table of plain C functions.
 *
 * vbi does not link MPI: every process start would load Open MPI's libraries (most of the start-up
 * of a `vbi --version`), and only a study launched by mpirun needs them. app/mpi_driver.cpp loads the
 * module libvbi_mpi.so (app/mpi_module.c, linked against MPI) with dlopen when an MPI launcher
 * started the process and calls MPI through this table. The table holds only C types, so the
 * module and vbi share no C++ runtime (vbi links libstdc++ statically). Every function returns
 * MPI's error code (0: MPI_SUCCESS); the communicator is always MPI_COMM_WORLD and the root of
 * the collectives is rank 0. */
#ifndef VBI_APP_MPI_MODULE_H
#define VBI_APP_MPI_MODULE_H

#ifdef __cplusplus
extern "C" {
#endif

/** Raised when the table changes, so that a stale module is refused rather than misused. */
#define VBI_MPI_MODULE_ABI 1

/** The element types of the messages. */
enum vbi_mpi_type { vbi_mpi_uint64 = 0, vbi_mpi_char = 1, vbi_mpi_double = 2 };

struct vbi_mpi_api {
  int abi; /**< VBI_MPI_MODULE_ABI of the module */
  /** MPI_Init_thread (MPI_THREAD_FUNNELED), then this rank and the number of ranks. */
  int (*init)(int* rank, int* size);
  /** MPI_Finalize unless already finalised. */
  int (*finalize)(void);
  int (*broadcast)(void* data, int count, int type);
  int (*send)(const void* data, int count, int type, int destination, int tag);
  int (*receive)(void* data, int count, int type, int source, int tag);
  /** MPI_Iprobe from any source: *found is 1 and *source the sender when a message waits. */
  int (*probe_any)(int tag, int* found, int* source);
  /** MPI_Gather of `count` elements a rank into `all` (significant on rank 0 only). */
  int (*gather)(const void* mine, void* all, int count, int type);
  int (*barrier)(void);
  /** MPI_Abort of every rank. */
  int (*abort_all)(int status);
};

/** The entry point vbi looks up with dlsym. */
#define VBI_MPI_MODULE_ENTRY "vbi_mpi_module_api"
typedef const struct vbi_mpi_api* (*vbi_mpi_module_entry)(void);

#ifdef __cplusplus
}
#endif

#endif
