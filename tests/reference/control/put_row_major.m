% put_row_major(fid, name, M): writes "  /* name */ {m11, m12, ..., mnn},\n" to fid, the matrix M row by
% row with 17 significant digits (every double round-trips exactly). Shared by the reference scripts here.
function put_row_major(fid, name, M)
  fprintf(fid, '  /* %s */ {', name);
  Mt = M.';
  v = Mt(:);
  for i = 1:numel(v)
    if i > 1, fprintf(fid, ', '); end
    fprintf(fid, '%.17g', v(i));
  end
  fprintf(fid, '},\n');
end
