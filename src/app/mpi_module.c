/* libvbi_mpi.so: the MPI calls of vbi study (app/mpi_module.h says why they are a module). */
#include "mpi_module.h"

#include <mpi.h>

static MPI_Datatype datatype(int type) {
  switch (type) {
    case vbi_mpi_char: return MPI_CHAR;
    case vbi_mpi_double: return MPI_DOUBLE;
    default: return MPI_UINT64_T;
  }
}

static int init(int* rank, int* size) {
  int provided = 0;
  int status = MPI_Init_thread(NULL, NULL, MPI_THREAD_FUNNELED, &provided);
  if (status != MPI_SUCCESS) return status;
  status = MPI_Comm_rank(MPI_COMM_WORLD, rank);
  if (status != MPI_SUCCESS) return status;
  return MPI_Comm_size(MPI_COMM_WORLD, size);
}

static int finalize(void) {
  int finalized = 0;
  MPI_Finalized(&finalized);
  return finalized ? MPI_SUCCESS : MPI_Finalize();
}

static int broadcast(void* data, int count, int type) {
  return MPI_Bcast(data, count, datatype(type), 0, MPI_COMM_WORLD);
}

static int send(const void* data, int count, int type, int destination, int tag) {
  return MPI_Send(data, count, datatype(type), destination, tag, MPI_COMM_WORLD);
}

static int receive(void* data, int count, int type, int source, int tag) {
  return MPI_Recv(data, count, datatype(type), source, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
}

static int probe_any(int tag, int* found, int* source) {
  MPI_Status status;
  const int result = MPI_Iprobe(MPI_ANY_SOURCE, tag, MPI_COMM_WORLD, found, &status);
  if (result == MPI_SUCCESS && *found) *source = status.MPI_SOURCE;
  return result;
}

static int gather(const void* mine, void* all, int count, int type) {
  return MPI_Gather(mine, count, datatype(type), all, count, datatype(type), 0, MPI_COMM_WORLD);
}

static int barrier(void) { return MPI_Barrier(MPI_COMM_WORLD); }

static int abort_all(int status) { return MPI_Abort(MPI_COMM_WORLD, status); }

__attribute__((visibility("default"))) const struct vbi_mpi_api* vbi_mpi_module_api(void) {
  static const struct vbi_mpi_api api = {VBI_MPI_MODULE_ABI, init, finalize, broadcast, send,
                                         receive, probe_any, gather, barrier, abort_all};
  return &api;
}
