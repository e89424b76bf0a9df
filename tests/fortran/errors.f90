! Errors come back through the optional ierr with the library's message, and
! the handles stay usable.
program errors
  use, intrinsic :: iso_c_binding, only: c_double
  use fretwear
  implicit none
  type(fw_params_t) :: prm
  type(fw_case_t) :: cs
  integer :: ierr
  real(c_double) :: x(1) = [0.0d0], out(1)
  call prm%create(FW_UNITS_DIMENSIONLESS)
  call prm%set(FW_P_BAR, -1.0d0, ierr)
  call expect(ierr == FW_ERR_BAD_PARAM, 'negative P_bar refused')
  call expect(index(prm%errmsg(), 'P_bar = -1') > 0, 'message names P_bar: ' // prm%errmsg())
  call prm%set(FW_E, 1.0d9, ierr)
  call expect(ierr == FW_ERR_UNKNOWN_KEY, 'SI key in a dimensionless set refused')
  call prm%set(FW_P_BAR, 0.631d-5)
  call prm%set(FW_Q_BAR, 0.31d-5)
  call prm%set(FW_KW_BAR, 0.0495d0)
  call prm%set(FW_D_BAR, 0.002d0)
  call prm%set(FW_GAMMA, 0.5d0)
  call prm%set(FW_NODES, 40.0d0)
  call cs%create(prm, ierr)
  call expect(ierr == FW_ERR_MISSING_PARAM, 'gamma > 0 without kappa_bar refused')
  call expect(index(prm%errmsg(), 'kappa_bar') > 0, 'message names kappa_bar: ' // prm%errmsg())
  call prm%set(FW_KAPPA_BAR, 1.1d0)
  call prm%set(FW_KT_BAR, 0.57d0)
  call cs%create(prm, ierr)
  call expect(ierr == FW_OK, 'the corrected set is accepted')
  call cs%sigma_xx(x, out, ierr)
  call expect(ierr == FW_ERR_MISSING_PARAM, 'sigma_xx without mu refused')
  call expect(index(cs%errmsg(), 'mu') > 0, 'message names mu: ' // cs%errmsg())
  call cs%asymptotic(FW_FIELD_PRESSURE, [cs%scalar(FW_SCALAR_C_STAR)], out, ierr)
  call expect(ierr == FW_ERR_DOMAIN, 'p_inf at x = c* is unbounded: refused')
  call cs%asymptotic(FW_FIELD_PRESSURE, x, out, ierr)
  call expect(ierr == FW_OK .and. out(1) > 0, 'p_inf(0) > 0')
  call cs%step_block(-1.0d0, ierr)
  call expect(ierr == FW_ERR_BAD_ARGUMENT, 'negative block refused')
  call cs%step_cycle(ierr)
  call expect(ierr == FW_OK, 'the case still steps')
  call expect(nint(cs%scalar(FW_SCALAR_N)) == 1, 'one cycle done')
  call cs%create_for_mesh_tol(prm, 1.0d2, 2.0d0, ierr)
  call expect(ierr == FW_ERR_BAD_ARGUMENT, 'mesh_tol >= 1 refused')
  call expect(index(prm%errmsg(), 'mesh_tol = 2') > 0, 'message names mesh_tol: ' // prm%errmsg())
  call cs%create_for_mesh_tol(prm, 1.0d2, 1.0d-2, ierr)
  call expect(ierr == FW_OK, 'a case on a mesh chosen for mesh_tol')
  call expect(nint(cs%scalar(FW_SCALAR_N)) == 100, 'at N = 100')
  call expect(nint(cs%scalar(FW_SCALAR_NODES)) >= 50, 'its n')
  call cs%destroy()
  call cs%step_cycle(ierr)
  call expect(ierr == FW_ERR_NULL, 'a destroyed case is refused, not a crash')
  call prm%destroy()
  call expect(len(fw_version()) > 0, 'version string')
  write (*, '(a)') 'all Fortran error checks passed'
contains
  subroutine expect(ok, what)
    logical, intent(in) :: ok
    character(*), intent(in) :: what
    if (.not. ok) then
      write (*, '(a)') 'FAILED: ' // what
      error stop 1
    end if
  end subroutine
end program
